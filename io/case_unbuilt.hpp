#pragma once
/// \file A case read for its key only (a sweep's reused designs): every key and file read and
/// checked as by io::read_case, the same content_hash and input_files, but a `type: turbulent`
/// wind not generated (seconds per field), so its system's wind is not usable for a run. Nothing is
/// built: the models' own checks are the first build's (a stage's), located by with_located_errors.
#include <string>
#include <vector>

#include "io/case_file.hpp"

namespace fowt::io {

struct UnbuiltCase {
  LoadedCase loaded;
  bool wind_pending = false;  ///< its wind is `type: turbulent`, not generated: load_case it to run
};

/// read_case without generating a turbulent wind field.
UnbuiltCase read_case_unbuilt(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace fowt::io
