// A test controller library in the Bladed DISCON style: the NREL 5 MW baseline controller, floating
// (OC3-Hywind) variant, written independently of control/baseline_controller.cpp from Jonkman et al.
// (2009) NREL/TP-500-38060 ch. 7 and the constants of data/nrel5mw/README.md ("Controller (no
// DISCON.IN)"). It talks only through the swap array, with the Bladed record numbers written out
// (1-based in the comments, avrSWAP[n - 1] in C). States persist between calls in static storage,
// as in a Fortran DISCON with SAVE variables.
//
// Test hooks: accINFILE "FAIL_INIT" makes the first call fail (aviFAIL = -1); "FAIL_AT_10S" makes
// the first call at t >= 10 s fail; "CRASH_AT_1S" makes the first call at t >= 1 s end the process
// with SIGSEGV, as a faulty controller does (the sweep's --isolate test); discon_test_calls(status)
// counts the calls per status.
#include <algorithm>
#include <csignal>
#include <cmath>
#include <cstring>

namespace {

// Constants (rad, s, N m, W; HSS speeds).
const double kCornerFreq = 1.570796;   // generator-speed filter corner [rad/s]
const double kPC_KI = 0.0008965149;    // floating (detuned) integral gain [-]
const double kPC_KK = 0.1099965;       // pitch where the gain halves [rad]
const double kPC_KP = 0.006275604;     // floating (detuned) proportional gain [s]
const double kPC_MaxPit = 1.570796;
const double kPC_MaxRat = 0.1396263;
const double kPC_MinPit = 0.0;
const double kPC_RefSpd = 122.9096;
const double kVS_CtInSp = 70.16224;
const double kVS_MaxRat = 15000.0;
const double kVS_MaxTq = 47402.91;
const double kVS_Rgn2K = 2.332287;
const double kVS_Rgn2Sp = 91.21091;
const double kVS_Rgn3MP = 0.01745329;
const double kVS_RtGnSp = 121.6805;
const double kVS_RtPwr = 5296610.0;
const double kVS_SlPc = 10.0;

// SAVE variables.
double GenSpeedF = 0.0, IntSpdErr = 0.0, LastGenTrq = 0.0, LastTime = 0.0;
double PitCom[3] = {0.0, 0.0, 0.0};
int calls_init = 0, calls_run = 0, calls_final = 0;

void set_message(char* avcMSG, int capacity, const char* text) {
  if (capacity <= 0) return;
  std::strncpy(avcMSG, text, static_cast<std::size_t>(capacity - 1));
  avcMSG[capacity - 1] = '\0';
}

double torque_law(double w, double pitch_prev) {
  const double VS_SySp = kVS_RtGnSp / (1.0 + 0.01 * kVS_SlPc);
  const double VS_Slope15 = kVS_Rgn2K * kVS_Rgn2Sp * kVS_Rgn2Sp / (kVS_Rgn2Sp - kVS_CtInSp);
  const double VS_Slope25 = (kVS_RtPwr / kVS_RtGnSp) / (kVS_RtGnSp - VS_SySp);
  const double VS_TrGnSp =
      (VS_Slope25 - std::sqrt(VS_Slope25 * (VS_Slope25 - 4.0 * kVS_Rgn2K * VS_SySp))) / (2.0 * kVS_Rgn2K);
  double q;
  if (w >= kVS_RtGnSp || pitch_prev >= kVS_Rgn3MP) {
    q = kVS_RtPwr / kPC_RefSpd;  // constant torque in region 3 (the floating change)
  } else if (w <= kVS_CtInSp) {
    q = 0.0;
  } else if (w < kVS_Rgn2Sp) {
    q = VS_Slope15 * (w - kVS_CtInSp);
  } else if (w < VS_TrGnSp) {
    q = kVS_Rgn2K * w * w;
  } else {
    q = VS_Slope25 * (w - VS_SySp);
  }
  return std::min(q, kVS_MaxTq);
}

}  // namespace

extern "C" int discon_test_calls(int status) {
  return status == 0 ? calls_init : status == 1 ? calls_run : calls_final;
}

extern "C" void DISCON(float* avrSWAP, int* aviFAIL, const char* accINFILE, const char* /*avcOUTNAME*/,
                       char* avcMSG) {
  const int iStatus = static_cast<int>(std::lround(avrSWAP[0]));  // record 1
  const double Time = avrSWAP[1];                                 // record 2
  const double BlPitch[3] = {avrSWAP[3], avrSWAP[32], avrSWAP[33]};  // records 4, 33, 34
  const double GenSpeed = avrSWAP[19];                            // record 20
  const int msg_capacity = static_cast<int>(avrSWAP[48]);         // record 49
  const int infile_len = static_cast<int>(avrSWAP[49]);           // record 50 (with the NUL)

  *aviFAIL = 0;
  const char* infile_end = static_cast<const char*>(std::memchr(accINFILE, '\0', static_cast<std::size_t>(infile_len)));
  const std::size_t n = infile_end ? static_cast<std::size_t>(infile_end - accINFILE) : static_cast<std::size_t>(infile_len);
  const bool fail_init = n == 9 && std::strncmp(accINFILE, "FAIL_INIT", 9) == 0;
  const bool fail_at_10 = n == 11 && std::strncmp(accINFILE, "FAIL_AT_10S", 11) == 0;
  const bool crash_at_1 = n == 11 && std::strncmp(accINFILE, "CRASH_AT_1S", 11) == 0;

  if (iStatus == -1) {
    ++calls_final;
    set_message(avcMSG, msg_capacity, "discon_baseline_test: finished");
    return;
  }
  if (iStatus == 0) {
    ++calls_init;
    if (fail_init) {
      *aviFAIL = -1;
      set_message(avcMSG, msg_capacity, "discon_baseline_test: asked to fail on the first call");
      return;
    }
    GenSpeedF = GenSpeed;
    for (int k = 0; k < 3; ++k) PitCom[k] = std::clamp(BlPitch[k], kPC_MinPit, kPC_MaxPit);
    const double GK = 1.0 / (1.0 + PitCom[0] / kPC_KK);
    IntSpdErr = PitCom[0] / (GK * kPC_KI);
    LastGenTrq = torque_law(GenSpeedF, PitCom[0]);
    LastTime = Time;
  } else {
    ++calls_run;
    if (crash_at_1 && Time >= 1.0) std::raise(SIGSEGV);
    if (fail_at_10 && Time >= 10.0) {
      *aviFAIL = -1;
      set_message(avcMSG, msg_capacity, "discon_baseline_test: asked to fail at 10 s");
      return;
    }
    const double ElapTime = Time - LastTime;
    if (ElapTime > 0.0) {
      // Filter.
      const double Alpha = std::exp(-ElapTime * kCornerFreq);
      GenSpeedF = (1.0 - Alpha) * GenSpeed + Alpha * GenSpeedF;
      // Torque, with the previous pitch command.
      double GenTrq = torque_law(GenSpeedF, PitCom[0]);
      const double TrqRate = std::clamp((GenTrq - LastGenTrq) / ElapTime, -kVS_MaxRat, kVS_MaxRat);
      GenTrq = LastGenTrq + TrqRate * ElapTime;
      LastGenTrq = GenTrq;
      // Pitch.
      const double GK = 1.0 / (1.0 + PitCom[0] / kPC_KK);
      const double SpdErr = GenSpeedF - kPC_RefSpd;
      IntSpdErr = std::clamp(IntSpdErr + SpdErr * ElapTime, kPC_MinPit / (GK * kPC_KI), kPC_MaxPit / (GK * kPC_KI));
      const double PitComT = std::clamp(GK * kPC_KP * SpdErr + GK * kPC_KI * IntSpdErr, kPC_MinPit, kPC_MaxPit);
      for (int k = 0; k < 3; ++k) {
        const double PitRate = std::clamp((PitComT - BlPitch[k]) / ElapTime, -kPC_MaxRat, kPC_MaxRat);
        PitCom[k] = std::clamp(BlPitch[k] + PitRate * ElapTime, kPC_MinPit, kPC_MaxPit);
      }
      LastTime = Time;
    }
  }
  avrSWAP[34] = 1.0f;                                // record 35: generator contactor on
  avrSWAP[35] = 0.0f;                                // record 36: shaft brake off
  avrSWAP[40] = 0.0f;                                // record 41: yaw actuator torque
  avrSWAP[54] = 0.0f;                                // record 55: pitch override 0 = use ours
  avrSWAP[55] = 0.0f;                                // record 56: torque override 0 = use ours
  avrSWAP[46] = static_cast<float>(LastGenTrq);      // record 47: demanded generator torque
  for (int k = 0; k < 3; ++k) avrSWAP[41 + k] = static_cast<float>(PitCom[k]);  // records 42-44
  avrSWAP[44] = static_cast<float>(PitCom[0]);       // record 45: collective pitch demand
}
