#pragma once
/// \file Record numbers of the Bladed-style DISCON swap array (avrSWAP), 1-based as in the Bladed
/// User Manual appendix and the OpenFAST ServoDyn "Legacy Bladed DLL interface channel usage"
/// table (docs/source/user/servodyn/SrvD--Ex.sum). In C the record n is avrSWAP[n - 1].
/// "in" = simulator to library, "out" = library to simulator.

namespace fowt::control::swap {

inline constexpr int kStatus = 1;                 ///< in: 0 first call, 1 later calls, -1 last call
inline constexpr int kTime = 2;                   ///< in: current time [s]
inline constexpr int kCommInterval = 3;           ///< in: communication interval [s]
inline constexpr int kBlade1Pitch = 4;            ///< in: blade 1 pitch [rad]
inline constexpr int kPitchSetpoint = 5;          ///< in: below-rated pitch set point [rad]
inline constexpr int kMinPitch = 6;               ///< in: minimum pitch [rad]
inline constexpr int kMaxPitch = 7;               ///< in: maximum pitch [rad]
inline constexpr int kMinPitchRate = 8;           ///< in: minimum (most negative) pitch rate [rad/s]
inline constexpr int kMaxPitchRate = 9;           ///< in: maximum pitch rate [rad/s]
inline constexpr int kPitchActuatorType = 10;     ///< in: 0 = position actuator, 1 = rate actuator
inline constexpr int kCurrentPitchDemand = 11;    ///< in: current demanded pitch [rad]
inline constexpr int kCurrentPitchRateDemand = 12;///< in: current demanded pitch rate [rad/s]
inline constexpr int kDemandedPower = 13;         ///< in: demanded power [W]
inline constexpr int kShaftPower = 14;            ///< in: measured shaft power [W]
inline constexpr int kElecPower = 15;             ///< in: measured electrical power [W]
inline constexpr int kOptimalModeGain = 16;       ///< in: optimal-mode gain [N m/(rad/s)^2]
inline constexpr int kMinGenSpeed = 17;           ///< in: minimum generator speed [rad/s]
inline constexpr int kOptModeMaxSpeed = 18;       ///< in: optimal-mode maximum speed [rad/s]
inline constexpr int kGenSpeedDemand = 19;        ///< in: demanded generator speed above rated [rad/s]
inline constexpr int kGenSpeed = 20;              ///< in: measured generator speed [rad/s]
inline constexpr int kRotorSpeed = 21;            ///< in: measured rotor speed [rad/s]
inline constexpr int kGenTorqueDemandAbove = 22;  ///< in: demanded generator torque above rated [N m]
inline constexpr int kGenTorque = 23;             ///< in: measured generator torque [N m]
inline constexpr int kYawError = 24;              ///< in: measured yaw error [rad]
inline constexpr int kTorqueTableStart = 25;      ///< in: start of the torque-speed look-up table
inline constexpr int kTorqueTablePoints = 26;     ///< in: number of look-up table points
inline constexpr int kHubWindSpeed = 27;          ///< in: hub wind speed [m/s]
inline constexpr int kPitchControlType = 28;      ///< in/out: 0 = collective (45), 1 = individual (42-44)
inline constexpr int kYawControlType = 29;        ///< in: 0 = yaw rate, 1 = yaw torque
inline constexpr int kBlade1RootOop = 30;         ///< in: blade 1 root out-of-plane moment [N m] (31, 32: blades 2, 3)
inline constexpr int kBlade2Pitch = 33;           ///< in: blade 2 pitch [rad]
inline constexpr int kBlade3Pitch = 34;           ///< in: blade 3 pitch [rad]
inline constexpr int kGeneratorContactor = 35;    ///< out (sent back next call): 0 off, 1 on
inline constexpr int kShaftBrake = 36;            ///< in/out: 0 off, 1 on
inline constexpr int kNacelleYaw = 37;            ///< in: nacelle yaw angle from North [rad]
inline constexpr int kYawTorqueDemand = 41;       ///< out: demanded yaw actuator torque (ignored)
inline constexpr int kBlade1PitchDemand = 42;     ///< out: individual pitch demand blade 1 [rad] (43, 44)
inline constexpr int kCollectivePitchDemand = 45; ///< out: demanded collective pitch [rad]
inline constexpr int kGenTorqueDemand = 47;       ///< out: demanded generator torque [N m]
inline constexpr int kYawRateDemand = 48;         ///< out: demanded nacelle yaw rate [rad/s] (ignored)
inline constexpr int kMessageLength = 49;         ///< in: capacity of avcMSG, including the NUL
inline constexpr int kInFileLength = 50;          ///< in: characters of accINFILE, including the NUL
inline constexpr int kOutNameLength = 51;         ///< in: characters of avcOUTNAME, including the NUL
inline constexpr int kTowerTopFaAccel = 53;       ///< in: tower-top fore-aft acceleration [m/s^2]
inline constexpr int kTowerTopSsAccel = 54;       ///< in: tower-top side-side acceleration [m/s^2]
inline constexpr int kPitchOverride = 55;         ///< out: 0 = the library's pitch demand is used
inline constexpr int kTorqueOverride = 56;        ///< out: 0 = the library's torque demand is used
inline constexpr int kAzimuth = 60;               ///< in: rotor azimuth [rad]
inline constexpr int kNumBlades = 61;             ///< in: number of blades
inline constexpr int kMaxLogChannels = 62;        ///< in: maximum number of logging channels
inline constexpr int kMaxOutNameChars = 64;       ///< in: capacity of avcOUTNAME
inline constexpr int kControllerState = 117;      ///< in: controller state (0)
inline constexpr int kArraySize = 129;            ///< in: size of the avrSWAP array

}  // namespace fowt::control::swap
