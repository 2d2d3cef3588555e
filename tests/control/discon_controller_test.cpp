// DISCON interface: the test library tests/control/discon_lib/discon_baseline.cpp (the floating
// baseline law written in the Bladed style, its own code) driven through DisconController must give
// the torque and pitch of the built-in BaselineController for the same inputs, within the single
// precision of the swap array. Swap records: Bladed User Manual appendix, as listed by OpenFAST
// ServoDyn (docs/source/user/servodyn/SrvD--Ex.sum): 1 status, 2 time, 3 interval, 4/33/34 blade
// pitch, 20 generator speed, 42-44 individual and 45 collective pitch demand, 47 torque demand,
// 49/50/51 string lengths, 129 array size.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <string>

#include "control/baseline_controller.hpp"
#include "control/discon_controller.hpp"
#include "control/discon_swap.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

using namespace fowt;
using namespace fowt::control;

namespace {

DisconParams test_params() {
  DisconParams p;
  p.library_path = FOWT_TEST_DISCON;
  return p;
}

// A scripted measurement sequence crossing regions 2, 2.5 and 3 (generator speed 98..134 rad/s),
// with blade pitches that differ per blade.
ControllerInput scripted(double t) {
  ControllerInput in;
  in.time_s = t;
  in.gen_speed_rads = 116.0 + 14.0 * std::sin(0.25 * t) + 4.0 * std::sin(1.7 * t);
  in.rotor_speed_rads = in.gen_speed_rads / 97.0;
  const double th = std::max(0.0, 0.06 + 0.08 * std::sin(0.21 * t));
  in.blade_pitch_rad = {th, th + 0.002, th + 0.004};
  in.gen_torque_Nm = 40000.0;
  in.elec_power_W = 4.7e6;
  in.hub_wind_speed_ms = 11.0 + std::sin(0.1 * t);
  return in;
}

// Calls of the test library per status, through its own counter. The test keeps the library
// loaded (its own dlopen handle) so the counters survive the controllers' dlclose.
struct CallCounter {
  void* handle = dlopen(FOWT_TEST_DISCON, RTLD_NOW | RTLD_LOCAL);
  int (*fn)(int) = handle ? reinterpret_cast<int (*)(int)>(dlsym(handle, "discon_test_calls")) : nullptr;
  ~CallCounter() {
    if (handle) dlclose(handle);
  }
  int operator()(int status) const { return fn ? fn(status) : -1; }
};

void compare_with_builtin(double dt, int steps, double torque_tol_Nm, double pitch_tol_rad, bool individual) {
  DisconParams dp = test_params();
  dp.individual_pitch = individual;
  dp.comm_interval_s = dt;
  DisconController ext(dp);
  BaselineController ref(BaselineControllerParams::nrel5mw_oc3_floating());
  ext.reset(scripted(0.0));
  ref.reset(scripted(0.0));
  EXPECT_NEAR(ext.output().gen_torque_Nm, ref.output().gen_torque_Nm, torque_tol_Nm);
  double max_dq = 0.0, max_dth = 0.0, min_pitch = 1.0, max_pitch = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const ControllerInput in = scripted(k * dt);
    const ControllerOutput a = ext.update(in);
    const ControllerOutput b = ref.update(in);
    max_dq = std::max(max_dq, std::abs(a.gen_torque_Nm - b.gen_torque_Nm));
    for (std::size_t j = 0; j < 3; ++j) {
      const double expected = individual ? b.pitch_demand_rad[j] : b.pitch_demand_rad[0];
      max_dth = std::max(max_dth, std::abs(a.pitch_demand_rad[j] - expected));
    }
    min_pitch = std::min(min_pitch, b.pitch_demand_rad[0]);
    max_pitch = std::max(max_pitch, b.pitch_demand_rad[0]);
    EXPECT_FALSE(a.brake_on);
    EXPECT_TRUE(a.generator_on);
  }
  EXPECT_LT(max_dq, torque_tol_Nm);
  EXPECT_LT(max_dth, pitch_tol_rad);
  EXPECT_LT(min_pitch, 0.01);  // the script exercises pitch at fine pitch and well above it
  EXPECT_GT(max_pitch, 0.05);
  ext.finish(scripted(steps * dt));
}

}  // namespace

TEST(DisconController, SameSequenceAsTheBuiltInBaseline) {
  // dt = 1/64 s: every time is exact in single precision, so only the float rounding of speeds,
  // pitches and demands remains (relative 6e-8: seen: 2e-3 N m on 43 kN m, 1e-8 rad on pitch).
  compare_with_builtin(1.0 / 64.0, 64 * 120, 0.01, 1e-7, false);
  compare_with_builtin(1.0 / 64.0, 64 * 60, 0.01, 1e-7, true);
  // dt = 0.0125 s (the OC4 step): the time in record 2 is rounded to float (7.6e-6 s near 100 s),
  // so the elapsed times differ by up to 1e-3 relative (seen: 0.1 N m, 6e-7 rad).
  compare_with_builtin(0.0125, 80 * 120, 0.5, 5e-6, false);
}

TEST(DisconController, StatusSequenceAndSentRecords) {
  const CallCounter calls;
  ASSERT_NE(calls.fn, nullptr);
  const int init0 = calls(0), run0 = calls(1), fin0 = calls(-1);
  {
    DisconController c(test_params());
    c.reset(scripted(0.0));
    EXPECT_EQ(calls(0), init0 + 1);  // record 1 = 0 on the first call
    const auto& s = c.swap();
    EXPECT_EQ(s[swap::kArraySize - 1], 3300.0f);                          // record 129
    EXPECT_EQ(s[swap::kMessageLength - 1], 1025.0f);                      // record 49
    EXPECT_EQ(s[swap::kInFileLength - 1], float(std::strlen("DISCON.IN") + 1));  // record 50
    EXPECT_EQ(s[swap::kOutNameLength - 1], float(std::strlen("fowtsim") + 1));   // record 51
    EXPECT_EQ(s[swap::kCommInterval - 1], 0.0125f);                       // record 3
    EXPECT_EQ(s[swap::kGenSpeed - 1], float(scripted(0.0).gen_speed_rads));      // record 20
    EXPECT_EQ(s[swap::kHubWindSpeed - 1], float(scripted(0.0).hub_wind_speed_ms));  // record 27
    EXPECT_EQ(s[swap::kBlade3Pitch - 1], float(scripted(0.0).blade_pitch_rad[2]));  // record 34
    EXPECT_EQ(s[swap::kNumBlades - 1], 3.0f);                              // record 61
    for (int k = 1; k <= 10; ++k) c.update(scripted(0.0125 * k));
    EXPECT_EQ(calls(1), run0 + 10);  // record 1 = 1 afterwards
    EXPECT_EQ(c.swap()[swap::kStatus - 1], 1.0f);
    EXPECT_EQ(c.swap()[swap::kTime - 1], 0.125f);  // record 2
    c.update(scripted(0.125));  // same time: held, no call
    EXPECT_EQ(calls(1), run0 + 10);
    c.finish(scripted(0.125));
    EXPECT_EQ(calls(-1), fin0 + 1);  // record 1 = -1 on the last call
    EXPECT_EQ(c.last_message(), "discon_baseline_test: finished");
  }
  EXPECT_EQ(calls(-1), fin0 + 1) << "no second last call after finish()";
  {
    DisconController c(test_params());
    c.reset(scripted(0.0));
    c.update(scripted(0.0125));
  }
  EXPECT_EQ(calls(-1), fin0 + 2) << "the destructor makes the last call when finish() was not called";
}

TEST(DisconController, MissingLibraryOrEntryPointIsAnInputErrorNamingThePath) {
  DisconParams p = test_params();
  p.library_path = "/nonexistent/dir/libnothing.so";
  try {
    DisconController c(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/libnothing.so"), std::string::npos) << e.what();
  }
  p = test_params();
  p.procedure = "DISCON_NOT_THERE";
  try {
    DisconController c(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(FOWT_TEST_DISCON), std::string::npos) << m;
    EXPECT_NE(m.find("DISCON_NOT_THERE"), std::string::npos) << m;
  }
  p = test_params();
  p.library_path = std::string(FOWT_SOURCE_DIR) + "/control/README.md";  // not a shared library
  EXPECT_THROW(DisconController c(p), InputError);
}

TEST(DisconController, LibraryFailureCarriesItsMessage) {
  // aviFAIL < 0 on the first call: nothing simulated yet -> InputError.
  DisconParams p = test_params();
  p.in_file = "FAIL_INIT";
  {
    DisconController c(p);
    try {
      c.reset(scripted(0.0));
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("asked to fail on the first call"), std::string::npos) << e.what();
    }
  }
  // aviFAIL < 0 later in the run -> NumericalError, with the time.
  p.in_file = "FAIL_AT_10S";
  DisconController c(p);
  c.reset(scripted(0.0));
  bool threw = false;
  for (int k = 1; k <= 1000 && !threw; ++k) {
    try {
      c.update(scripted(0.0125 * k));
    } catch (const NumericalError& e) {
      threw = true;
      const std::string m = e.what();
      EXPECT_NE(m.find("asked to fail at 10 s"), std::string::npos) << m;
      EXPECT_NE(m.find("t = 10"), std::string::npos) << m;
      EXPECT_EQ(k, 800);
    }
  }
  EXPECT_TRUE(threw);
}

TEST(DisconController, StatesCannotBeSaved) {
  DisconController c(test_params());
  c.reset(scripted(0.0));
  EXPECT_THROW(c.save_state(), Error);
}

// Record 28, pitch control: sent as `individual_pitch` on the first call (0 here), then as the
// library left it. The cyclic test library (tests/control/discon_lib/discon_cyclic.cpp) sets it to
// 1 and puts blade k's demand, collective + 2 deg sin(azimuth + 120 deg (k - 1)), in record 42 + k - 1:
// the controller reads the three, each its own; the baseline library leaves 28 at 0 and its
// collective (record 45) goes to every blade.
TEST(DisconController, PitchControlRecordSelectsIndividualDemands) {
  DisconParams p = test_params();
  p.library_path = FOWT_TEST_DISCON_CYCLIC;
  DisconController c(p);
  ControllerInput in = scripted(0.0);
  in.blade_pitch_rad = {0.05, 0.05, 0.05};
  c.reset(in);
  EXPECT_EQ(c.swap()[swap::kPitchControlType - 1], 1.0f);
  const double A = 2.0 * kDegToRad;
  for (int k = 1; k <= 40; ++k) {
    in = scripted(0.0125 * k);
    in.azimuth_rad = 0.16 * k;
    in.blade_pitch_rad = c.output().pitch_demand_rad;  // the blades at their demands
    const ControllerOutput o = c.update(in);
    ASSERT_EQ(c.swap()[swap::kPitchControlType - 1], 1.0f) << "sent back as the library returned it";
    const double theta_c = c.swap()[swap::kCollectivePitchDemand - 1];
    for (int b = 0; b < 3; ++b) {
      EXPECT_NEAR(o.pitch_demand_rad[static_cast<std::size_t>(b)],
                  theta_c + A * std::sin(in.azimuth_rad + 2.0 * kPi * b / 3.0), 1e-6)
          << "blade " << b + 1 << " at call " << k;
    }
  }
  c.finish(in);

  DisconController collective(test_params());
  ControllerInput uneven = scripted(0.0);
  collective.reset(uneven);
  for (int k = 1; k <= 10; ++k) {
    uneven = scripted(0.0125 * k);
    const ControllerOutput o = collective.update(uneven);
    EXPECT_EQ(collective.swap()[swap::kPitchControlType - 1], 0.0f);
    // With record 28 = 0 only record 45 is read (the library also fills 42-44).
    EXPECT_EQ(o.pitch_demand_rad[0], double(collective.swap()[swap::kCollectivePitchDemand - 1]));
    EXPECT_EQ(o.pitch_demand_rad[1], o.pitch_demand_rad[0]);
    EXPECT_EQ(o.pitch_demand_rad[2], o.pitch_demand_rad[0]);
  }
}
