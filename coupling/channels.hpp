#pragma once
/// \file Output channels: names, units and how each is computed from the platform snapshot.
#include <functional>
#include <string>
#include <vector>

#include "coupling/channel.hpp"
#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

/// Every channel this system can produce (names listed in docs/channels.md), the load modules' own
/// (LoadModule::add_channels) last.
std::vector<Channel> available_channels(const FloatingPlatform& sys);

/// The flexible tower's channels (TTDspFA, YawBrTD*, TwrBs*, YawBr*, Q_T*), appended to `c`; none
/// without a tower (tower_channels.cpp).
void add_tower_channels(const FloatingPlatform& sys, std::vector<Channel>& c);

/// The rotor's channels (RotSpeed, GenPwr, RotThrust, BldPitch1, ...; rotor_channels.cpp).
void add_rotor_channels(const FloatingPlatform& sys, std::vector<Channel>& c);

/// Heel and metacentric heights (PtfmHeel, PtfmGMT, PtfmGML) and, with compartments, the flooding
/// channels (FldMass<k>, FldFill<k>, FldLevel<k>, FldQ<k>, FldMassTot, FldQSea, EventCount;
/// flooding_channels.cpp).
void add_flooding_channels(const FloatingPlatform& sys, std::vector<Channel>& c);

/// The default selection when a case lists none.
std::vector<std::string> default_channel_names(const FloatingPlatform& sys);

/// Picks `names` from the available channels; unknown names are InputErrors with a suggestion.
std::vector<Channel> select_channels(const FloatingPlatform& sys, const std::vector<std::string>& names,
                                     const std::string& key_path);

}  // namespace fowt::coupling
