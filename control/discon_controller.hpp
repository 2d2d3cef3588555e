#pragma once
/// \file An external controller in a Bladed-style shared library (the DISCON interface used by
/// Bladed, OpenFAST ServoDyn and ROSCO), loaded with dlopen:
///
///   extern "C" void DISCON(float* avrSWAP, int* aviFAIL, const char* accINFILE,
///                          const char* avcOUTNAME, char* avcMSG);
///
/// Every call fills the swap array with the measurements (records in control/discon_swap.hpp and
/// control/README.md; the three blades' measured pitch in 4, 33, 34), calls the procedure, and reads
/// back the demanded pitch, the generator torque (47), the generator contactor (35) and the shaft
/// brake (36). The pitch-control flag, record 28, says which pitch records hold the demand:
/// 0 = collective (record 45, every blade), 1 = individual (42, 43, 44: blades 1, 2, 3). It is sent
/// as DisconParams::individual_pitch on the first call (ServoDyn's Ptch_Cntrl; ROSCO refuses IPC
/// when it is 0), and on later calls as the library left it, like 35 and 36: a library that sets it
/// to 1 itself commands its blades individually from then on. Any other value is an error. Status (record 1) is 0 on the call made by `reset`, 1 on `update`, -1 on `finish`
/// (also made by the destructor when `finish` was not called). aviFAIL < 0 is an error carrying
/// the library's message: InputError on the first call (nothing simulated yet), NumericalError
/// later; aviFAIL > 0 keeps the message as a warning (`last_message`).
///
/// Note: the swap array is single precision, so times, speeds and demands pass with ~7 digits.
/// Two DisconController objects on the same library file share its static data (dlopen returns
/// the same handle); use copies of the library file for several turbines in one process.
#include <string>
#include <vector>

#include "control/controller.hpp"

namespace fowt::control {

/// Settings of the Bladed interface (the ServoDyn "BLADED INTERFACE" block; SI units).
struct DisconParams {
  std::string library_path;            ///< shared library (.so); a path with '/' is used as given
  std::string procedure = "DISCON";    ///< entry point [DLL_ProcName]
  std::string in_file = "DISCON.IN";   ///< passed as accINFILE [DLL_InFile]
  std::string out_name = "fowtsim";    ///< passed as avcOUTNAME (root name for the library's files)
  double comm_interval_s = 0.0125;     ///< record 3, and the call interval [DLL_DT] [s]
  bool individual_pitch = false;       ///< record 28 on the first call: 1 = read 42-44 instead of 45 [Ptch_Cntrl]
  int num_blades = 3;                  ///< record 61 (1..3)
  double pitch_setpoint_rad = 0.0;     ///< record 5  [Ptch_SetPnt]
  double min_pitch_rad = 0.0;          ///< record 6  [Ptch_Min]
  double max_pitch_rad = 0.0;          ///< record 7  [Ptch_Max]
  double min_pitch_rate_rads = 0.0;    ///< record 8  [PtchRate_Min]
  double max_pitch_rate_rads = 0.0;    ///< record 9  [PtchRate_Max]
  double demanded_power_W = 0.0;       ///< record 13 [GenPwr_Dem]
  double optimal_mode_gain = 0.0;      ///< record 16 [Gain_OM] [N m/(rad/s)^2]
  double min_gen_speed_rads = 0.0;     ///< record 17 [GenSpd_MinOM]
  double opt_mode_max_speed_rads = 0.0;///< record 18 [GenSpd_MaxOM]
  double gen_speed_demand_rads = 0.0;  ///< record 19 [GenSpd_Dem]
  double gen_torque_demand_Nm = 0.0;   ///< record 22 [GenTrq_Dem]
  int swap_size = 3300;                ///< length of avrSWAP (record 129), >= 129
  bool operator==(const DisconParams&) const = default;
};

class DisconController final : public Controller {
 public:
  using Procedure = void (*)(float* avrSWAP, int* aviFAIL, const char* accINFILE, const char* avcOUTNAME,
                             char* avcMSG);

  /// Loads the library and finds the procedure. Throws InputError naming the path when the
  /// library cannot be loaded or lacks the procedure, or for bad parameters.
  explicit DisconController(const DisconParams& params);
  ~DisconController() override;
  DisconController(const DisconController&) = delete;
  DisconController& operator=(const DisconController&) = delete;

  void reset(const ControllerInput& at_start) override;
  ControllerOutput update(const ControllerInput& in) override;
  void finish(const ControllerInput& last) override;
  const ControllerOutput& output() const override { return out_; }
  double sample_interval_s() const override { return p_.comm_interval_s; }

  /// The swap array after the last call (record n is `swap()[n - 1]`).
  const std::vector<float>& swap() const { return swap_; }
  /// The message returned by the last call (empty if none).
  std::string last_message() const;
  /// aviFAIL of the last call.
  int last_fail_flag() const { return fail_; }
  const DisconParams& params() const { return p_; }

 private:
  void call(int status, const ControllerInput& in);

  DisconParams p_;
  void* handle_ = nullptr;
  Procedure proc_ = nullptr;
  std::vector<float> swap_;
  std::vector<char> in_file_, out_name_, msg_;
  int fail_ = 0;
  ControllerOutput out_;
  ControllerInput last_in_;
  bool initialised_ = false;
  bool finished_ = false;
};

}  // namespace fowt::control
