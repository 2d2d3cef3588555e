#pragma once
/// \file Turbulent full-field wind: velocities on a y-z grid versus time (TurbSim .bts; reader in
/// io/turbsim_bts.hpp), convected by Taylor's frozen turbulence as InflowWind does.
#include <memory>
#include <string>
#include <vector>

#include "aero/wind_field.hpp"
#include "core/types.hpp"

namespace fowt::aero {

/// The gridded data, in the wind frame (x' along the mean flow, z' up), SI. Heights are above the
/// surface (FullFieldOptions::surface_level_m). Grid column iy is at y' = -(ny-1) dy/2 + iy dy (the
/// grid is centred on y' = 0, as InflowWind places it), row iz at z_bottom + iz dz, time step it at
/// t = it dt. Tower points (TurbSim's tower line) hang at y' = 0 below the grid: point k at
/// z_bottom - k dz (k = 0 is level with the lowest grid row).
struct FullFieldData {
  int ny = 0, nz = 0, nt = 0, n_tower = 0;
  double dy_m = 0.0, dz_m = 0.0, dt_s = 0.0;
  double z_bottom_m = 0.0;      ///< height of the lowest grid row [m]
  double hub_height_m = 0.0;    ///< TurbSim's hub (reference) height [m]
  double mean_speed_ms = 0.0;   ///< mean hub-height speed U [m/s]: the Taylor convection speed
  bool periodic = false;        ///< TurbSim ID 8: the series repeats with period nt dt
  /// (u, v, w) [m/s]: grid[((it nz + iz) ny + iy) 3 + c]; tower[(it n_tower + k) 3 + c].
  std::vector<float> grid;
  std::vector<float> tower;
  std::string source;  ///< where it came from (file name), for messages

  std::size_t grid_index(int it, int iz, int iy) const {
    return ((static_cast<std::size_t>(it) * nz + iz) * ny + iy) * 3;
  }
  std::size_t tower_index(int it, int k) const { return (static_cast<std::size_t>(it) * n_tower + k) * 3; }
  /// Throws InputError (naming `source`) unless sizes and spacings are positive, ny, nz, nt >= 2,
  /// U > 0, and the arrays have the sizes above.
  void validate() const;
  bool operator==(const FullFieldData&) const = default;
};

/// What to do with a point outside the data (laterally, above the grid, below it without tower
/// points, or, for a non-periodic file, outside the time span).
enum class OutOfGrid {
  error,  ///< throw NumericalError naming the point and the grid (InflowWind's behaviour)
  clamp,  ///< hold the nearest edge value (time: the first/last step); below a grid without tower
          ///< points, go linearly from the lowest row to zero at the surface (InflowWind's
          ///< extrapolation for points allowed outside the box)
};

struct FullFieldOptions {
  /// Rotation of the grid about the vertical through the origin: the wind travels towards beta,
  /// counter-clockwise from +x (docs/conventions.md; InflowWind PropagationDir = -beta).
  double direction_rad = 0.0;
  /// Upflow: the grid is tilted about the hub point (0, 0, surface + hub height) by theta
  /// (positive: x' rises), as InflowWind's VFlowAng rotates the box.
  double upflow_rad = 0.0;
  double surface_level_m = 0.0;  ///< global z of the level the file's heights are measured from [m]
  OutOfGrid out_of_grid = OutOfGrid::error;
  bool operator==(const FullFieldOptions&) const = default;
};

/// Taylor's frozen turbulence (InflowWind): the grid convects along x' at U = mean_speed_ms. A point
/// at x' samples the file at time tau = t + (x0 - x')/U, where x0 = 0 for periodic files and
/// x0 = (ny-1) dy/2 for non-periodic ones (the grid starts half its width upwind of x' = 0, so a
/// rotor of the grid's size is inside at t = 0). Periodic files wrap: tau mod nt dt, with the last
/// step interpolated towards the first. Non-periodic files span tau in [0, (nt-1) dt].
/// Interpolation: trilinear in (y', z', tau) inside the grid; below the grid, linear along the tower
/// line in (z', tau), independent of y' (InflowWind without extrapolation), then linearly to zero at
/// the surface below the last tower point. Zero at and below the surface (h <= 0).
/// velocity() is O(1) and allocates nothing (except to build the message of a thrown error).
class FullFieldWind final : public WindField {
 public:
  /// Validates `data` (throws InputError).
  FullFieldWind(FullFieldData data, const FullFieldOptions& options);
  /// The same on data shared with others (a case's field, read once, used by every run of it).
  FullFieldWind(std::shared_ptr<const FullFieldData> data, const FullFieldOptions& options);
  Vec3 velocity(double t_s, const Vec3& x_m) const override;
  double reference_speed() const override { return d_.mean_speed_ms; }

  const FullFieldData& data() const { return *data_; }
  const FullFieldOptions& options() const { return o_; }
  /// Time span the field covers for a point at x' = 0 without wrapping: [t_begin, t_end] [s]
  /// (non-periodic: [-x0/U, (nt-1) dt - x0/U]; periodic: [0, nt dt], repeating).
  double t_begin_s() const;
  double t_end_s() const;

 private:
  [[noreturn]] void fail(const char* what, double t_s, const Vec3& x_m) const;
  std::shared_ptr<const FullFieldData> data_;
  const FullFieldData& d_;  // *data_
  FullFieldOptions o_;
  Mat3 rot_;        ///< wind frame -> global (columns: x', y', z')
  Vec3 pivot_;      ///< rotation centre (0, 0, surface + hub height)
  double x0_m_ = 0.0;
  double y_half_m_ = 0.0;
  double z_top_m_ = 0.0;
};

}  // namespace fowt::aero
