// A test controller library in the Bladed DISCON style that commands individual blade pitch: the
// baseline law of discon_baseline.cpp for the generator torque and the collective pitch, plus a
// fixed cyclic pitch, each blade pitched by
//   theta_k = theta_collective + A sin(psi + 2 pi (k - 1) / 3),   k = 1, 2, 3,  A = 2 deg,
// psi the rotor azimuth of blade 1 (record 60), psi + 2 pi (k - 1) / 3 that of blade k: every blade
// is at its most feathered as it passes azimuth 90 deg. It returns the three demands in records
// 42-44 and sets record 28 (pitch control) to 1, individual, on every call.
//
// The baseline law rate-limits each blade from its measured pitch; here it sees the mean of the
// three (the collective part: the cyclic parts of three blades 120 deg apart sum to zero), so its
// rate limit acts on the collective demand only. Its states are its own (static storage of this
// library, not of discon_baseline_test).

// The baseline law, under another name.
#define DISCON discon_baseline_collective
#include "discon_baseline.cpp"
#undef DISCON

namespace {

const double kCyclicAmplitude = 2.0 * 3.14159265358979323846 / 180.0;  // [rad]
const double kTwoPi = 2.0 * 3.14159265358979323846;

}  // namespace

extern "C" void DISCON(float* avrSWAP, int* aviFAIL, const char* accINFILE, const char* avcOUTNAME, char* avcMSG) {
  const int iStatus = static_cast<int>(std::lround(avrSWAP[0]));  // record 1
  float* const measured[3] = {&avrSWAP[3], &avrSWAP[32], &avrSWAP[33]};  // records 4, 33, 34
  const float pitch[3] = {*measured[0], *measured[1], *measured[2]};
  const float collective = static_cast<float>((static_cast<double>(pitch[0]) + pitch[1] + pitch[2]) / 3.0);
  for (float* m : measured) *m = collective;
  discon_baseline_collective(avrSWAP, aviFAIL, accINFILE, avcOUTNAME, avcMSG);
  for (int k = 0; k < 3; ++k) *measured[k] = pitch[k];  // the records as the simulator sent them
  if (*aviFAIL < 0 || iStatus == -1) return;
  const double psi = avrSWAP[59];           // record 60: azimuth of blade 1
  const double theta_c = avrSWAP[44];       // record 45: the baseline's collective demand
  for (int k = 0; k < 3; ++k)               // records 42-44
    avrSWAP[41 + k] = static_cast<float>(theta_c + kCyclicAmplitude * std::sin(psi + kTwoPi * k / 3.0));
  avrSWAP[27] = 1.0f;                       // record 28: individual pitch
}
