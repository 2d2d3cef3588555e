/// \file Bladed-style DISCON controller library, loaded with dlopen.
#include "control/discon_controller.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "control/discon_swap.hpp"
#include "core/error.hpp"

namespace fowt::control {

namespace {

constexpr std::size_t kMessageCapacity = 1025;  // 1024 characters + NUL (as ServoDyn)

std::vector<char> c_string(const std::string& s) {
  std::vector<char> v(s.begin(), s.end());
  v.push_back('\0');
  return v;
}

}  // namespace

DisconController::DisconController(const DisconParams& params) : p_(params) {
  ErrorList errs;
  const std::string where = "control.discon";
  if (p_.library_path.empty()) errs.add(where + ".library_path: empty; expected the path of a DISCON library");
  if (p_.procedure.empty()) errs.add(where + ".procedure: empty; expected the entry point name (DISCON)");
  errs.check(std::isfinite(p_.comm_interval_s) && p_.comm_interval_s > 0.0, where, "comm_interval_s",
             p_.comm_interval_s, "a finite value > 0");
  errs.check(p_.num_blades >= 1 && p_.num_blades <= 3, where, "num_blades", p_.num_blades, "1, 2 or 3");
  errs.check(p_.swap_size >= swap::kArraySize, where, "swap_size", p_.swap_size, ">= 129");
  errs.throw_if_any();

  dlerror();
  handle_ = dlopen(p_.library_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    throw InputError("control.discon.library_path: cannot load controller library '" + p_.library_path +
                     "': " + (why ? why : "unknown dlopen error"));
  }
  dlerror();
  void* sym = dlsym(handle_, p_.procedure.c_str());
  const char* why = dlerror();
  if (!sym || why) {
    const std::string msg = "control.discon.procedure: controller library '" + p_.library_path +
                            "' has no entry point '" + p_.procedure + "'" + (why ? std::string(": ") + why : "");
    dlclose(handle_);
    handle_ = nullptr;
    throw InputError(msg);
  }
  proc_ = reinterpret_cast<Procedure>(sym);

  swap_.assign(static_cast<std::size_t>(p_.swap_size), 0.0f);
  in_file_ = c_string(p_.in_file);
  out_name_ = c_string(p_.out_name);
  msg_.assign(kMessageCapacity, '\0');
}

DisconController::~DisconController() {
  if (initialised_ && !finished_) {
    try {
      finish(last_in_);
    } catch (...) {  // a destructor must not throw; the last call is a courtesy to the library
    }
  }
  if (handle_) dlclose(handle_);
}

std::string DisconController::last_message() const {
  return std::string(msg_.data(), strnlen(msg_.data(), msg_.size()));
}

void DisconController::call(int status, const ControllerInput& in) {
  auto rec = [this](int n) -> float& { return swap_[static_cast<std::size_t>(n - 1)]; };
  auto f = [](double x) { return static_cast<float>(x); };

  rec(swap::kStatus) = f(status);
  rec(swap::kTime) = f(in.time_s);
  rec(swap::kCommInterval) = f(p_.comm_interval_s);
  rec(swap::kBlade1Pitch) = f(in.blade_pitch_rad[0]);
  rec(swap::kPitchSetpoint) = f(p_.pitch_setpoint_rad);
  rec(swap::kMinPitch) = f(p_.min_pitch_rad);
  rec(swap::kMaxPitch) = f(p_.max_pitch_rad);
  rec(swap::kMinPitchRate) = f(p_.min_pitch_rate_rads);
  rec(swap::kMaxPitchRate) = f(p_.max_pitch_rate_rads);
  rec(swap::kPitchActuatorType) = 0.0f;
  rec(swap::kCurrentPitchDemand) = f(status == 0 ? in.blade_pitch_rad[0] : out_.pitch_demand_rad[0]);
  rec(swap::kCurrentPitchRateDemand) = 0.0f;
  rec(swap::kDemandedPower) = f(p_.demanded_power_W);
  rec(swap::kShaftPower) = f(in.shaft_power_W);
  rec(swap::kElecPower) = f(in.elec_power_W);
  rec(swap::kOptimalModeGain) = f(p_.optimal_mode_gain);
  rec(swap::kMinGenSpeed) = f(p_.min_gen_speed_rads);
  rec(swap::kOptModeMaxSpeed) = f(p_.opt_mode_max_speed_rads);
  rec(swap::kGenSpeedDemand) = f(p_.gen_speed_demand_rads);
  rec(swap::kGenSpeed) = f(in.gen_speed_rads);
  rec(swap::kRotorSpeed) = f(in.rotor_speed_rads);
  rec(swap::kGenTorqueDemandAbove) = f(p_.gen_torque_demand_Nm);
  rec(swap::kGenTorque) = f(in.gen_torque_Nm);
  rec(swap::kYawError) = f(in.yaw_error_rad);
  rec(swap::kTorqueTableStart) = 0.0f;
  rec(swap::kTorqueTablePoints) = 0.0f;
  rec(swap::kHubWindSpeed) = f(in.hub_wind_speed_ms);
  rec(swap::kYawControlType) = 0.0f;
  for (int k = 0; k < 3; ++k) rec(swap::kBlade1RootOop + k) = f(in.blade_root_oop_Nm[static_cast<std::size_t>(k)]);
  rec(swap::kBlade2Pitch) = f(in.blade_pitch_rad[1]);
  rec(swap::kBlade3Pitch) = f(in.blade_pitch_rad[2]);
  if (status == 0) {
    rec(swap::kPitchControlType) = p_.individual_pitch ? 1.0f : 0.0f;
    rec(swap::kGeneratorContactor) = 1.0f;  // generator on at the start
    rec(swap::kShaftBrake) = 0.0f;
  }  // later calls send back what the library returned (28, 35, 36)
  rec(swap::kNacelleYaw) = f(in.nacelle_yaw_rad);
  rec(swap::kMessageLength) = f(static_cast<double>(msg_.size()));
  rec(swap::kInFileLength) = f(static_cast<double>(in_file_.size()));
  rec(swap::kOutNameLength) = f(static_cast<double>(out_name_.size()));
  rec(swap::kTowerTopFaAccel) = f(in.tower_top_fa_accel_ms2);
  rec(swap::kTowerTopSsAccel) = f(in.tower_top_ss_accel_ms2);
  rec(swap::kPitchOverride) = 0.0f;
  rec(swap::kTorqueOverride) = 0.0f;
  rec(swap::kAzimuth) = f(in.azimuth_rad);
  rec(swap::kNumBlades) = f(p_.num_blades);
  rec(swap::kMaxLogChannels) = 0.0f;  // no logging channels are read back
  rec(swap::kMaxOutNameChars) = f(static_cast<double>(out_name_.size()));
  rec(swap::kControllerState) = 0.0f;
  rec(swap::kArraySize) = f(p_.swap_size);

  fail_ = 0;
  msg_[0] = '\0';
  msg_.back() = '\0';
  proc_(swap_.data(), &fail_, in_file_.data(), out_name_.data(), msg_.data());
  msg_.back() = '\0';

  // Errors: before anything is simulated they are input errors (exit 2), later numerical (exit 3).
  auto fail = [&](const std::string& what) {
    std::ostringstream os;
    os << "control.discon: controller library '" << p_.library_path << "' (status " << status << ", t = "
       << in.time_s << " s): " << what;
    if (status == 0) throw InputError(os.str());
    throw NumericalError(os.str());
  };
  if (fail_ < 0) fail("failed (aviFAIL = " + std::to_string(fail_) + "): " + last_message());
  if (status == -1) return;

  const float contactor = rec(swap::kGeneratorContactor);
  const float brake = rec(swap::kShaftBrake);
  const float pitch_mode = rec(swap::kPitchControlType);
  if (rec(swap::kPitchOverride) != 0.0f) fail("record 55 (pitch override) is not 0; only 0 is supported");
  if (rec(swap::kTorqueOverride) != 0.0f) fail("record 56 (torque override) is not 0; only 0 is supported");
  if (brake != 0.0f && brake != 1.0f) fail("record 36 (shaft brake) = " + std::to_string(brake) + "; expected 0 or 1");
  if (pitch_mode != 0.0f && pitch_mode != 1.0f)
    fail("record 28 (pitch control) = " + std::to_string(pitch_mode) + "; expected 0 (collective) or 1 (individual)");

  // Individual pitch (record 28 = 1): blade k's demand in record 42 + k (blades past num_blades
  // take blade 1's); collective: record 45 for every blade.
  ControllerOutput o;
  const bool individual = pitch_mode == 1.0f;
  for (int k = 0; k < 3; ++k) {
    const int r = !individual ? swap::kCollectivePitchDemand : swap::kBlade1PitchDemand + (k < p_.num_blades ? k : 0);
    o.pitch_demand_rad[static_cast<std::size_t>(k)] = rec(r);
  }
  o.generator_on = contactor != 0.0f;
  o.gen_torque_Nm = o.generator_on ? rec(swap::kGenTorqueDemand) : 0.0;
  o.brake_on = brake != 0.0f;
  o.mode = ControllerMode::operating;
  if (!std::isfinite(o.gen_torque_Nm)) fail("record 47 (generator torque demand) is not finite");
  for (double th : o.pitch_demand_rad) {
    if (!std::isfinite(th)) fail("a pitch demand (record 45 or 42-44) is not finite");
  }
  out_ = o;
}

void DisconController::reset(const ControllerInput& at_start) {
  std::fill(swap_.begin(), swap_.end(), 0.0f);
  finished_ = false;
  out_ = ControllerOutput{};
  call(0, at_start);
  last_in_ = at_start;
  initialised_ = true;
}

ControllerOutput DisconController::update(const ControllerInput& in) {
  if (!initialised_ || finished_) throw Error("control.discon: update() called before reset() or after finish()");
  if (!(in.time_s > last_in_.time_s)) return out_;
  call(1, in);
  last_in_ = in;
  return out_;
}

void DisconController::finish(const ControllerInput& last) {
  if (!initialised_ || finished_) return;
  finished_ = true;
  call(-1, last);
}

}  // namespace fowt::control
