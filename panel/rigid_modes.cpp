#include "panel/rigid_modes.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/LU>

#include "core/error.hpp"
#include "panel/dispersion.hpp"
#include "panel/waterline_lid.hpp"

namespace fowt::panel {
namespace {

/// A reflection of the given panels in the planes of symmetry: (sx, sy) = (-1, 1) reflects x.
struct Image {
  int sx = 1, sy = 1;
  std::vector<PanelGeometry> panels;
};

Panel reflect(const Panel& p, int sx, int sy) {
  Panel r = p;
  const bool flip = (sx * sy) < 0;  // one reflection turns the orientation round, two restore it
  for (int k = 0; k < 4; ++k) {
    r.v[k] = flip ? p.v[3 - k] : p.v[k];
    r.v[k].x() *= sx;
    r.v[k].y() *= sy;
  }
  return r;
}

/// The parity of each mode under x -> -x and y -> -y: surge (-, +), sway (+, -), heave (+, +),
/// roll (+, -), pitch (-, +), yaw (-, -) (of the generalised normal (n, x x n)).
constexpr std::array<std::array<int, 2>, 6> kParity{{{-1, 1}, {1, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};

/// A parity class of the modes under the planes of symmetry used: (ex, ey), the sign a function
/// of the class takes at x's (y's) reflection.
struct ParityClass {
  int ex = 1, ey = 1;
};

/// The weight of an image in a parity class: the sign a function of that class takes there.
double weight(const Image& im, int ex, int ey) { return (im.sx < 0 ? ex : 1) * (im.sy < 0 ? ey : 1); }

/// Fills the normal-velocity (K) and potential (S) influence matrices of each parity class, row i
/// at the given panel i's centroid, column j the given panel j with its images weighted by the
/// class's parity: each influence computed once, added to every class.
/// Rows from `nb` on are the lid's (irregular_lid): their equation is phi + (2 pi / nu) sigma = 0
/// (see solve_rigid_modes), so K holds the potential influence there and 2 pi / nu on the diagonal.
template <class Scalar>
void assemble(const std::vector<PanelGeometry>& p, std::size_t nb, const std::vector<Image>& images,
              const std::vector<ParityClass>& classes, const GreenFunction& g, std::vector<Eigen::Matrix<Scalar, -1, -1>>& K,
              std::vector<Eigen::Matrix<Scalar, -1, -1>>& S) {
  const auto n = static_cast<Eigen::Index>(p.size());
  const std::size_t nc = classes.size();
  K.assign(nc, Eigen::Matrix<Scalar, -1, -1>::Zero(n, n));
  S.assign(nc, Eigen::Matrix<Scalar, -1, -1>::Zero(n, n));
  const auto* rankine = dynamic_cast<const RankineGreenFunction*>(&g);
#pragma omp parallel for schedule(dynamic, 8)
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3& x = p[i].centroid;
    for (const Image& im : images) {
      const bool direct = im.sx > 0 && im.sy > 0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const PanelGeometry& q = im.panels[j];
        const bool self = direct && i == j;
        Scalar phi, kn;
        if constexpr (std::is_same_v<Scalar, double>) {
          Vec3 grad;
          if (rankine) {
            rankine->real_influence(q, x, self, phi, grad);
          } else {
            const Influence f = g.influence(q, x, self);
            phi = f.phi.real();
            grad = f.grad.real();
          }
          kn = grad.dot(p[i].normal);
        } else {
          const Influence f = g.influence(q, x, self);
          kn = p[i].normal.cast<std::complex<double>>().dot(f.grad);  // dot() conjugates its left side: n real
          phi = f.phi;
        }
        if (static_cast<std::size_t>(i) >= nb) kn = phi + (self ? 2.0 * kPi / g.free_surface_nu() : 0.0);
        for (std::size_t c = 0; c < nc; ++c) {
          const double w = weight(im, classes[c].ex, classes[c].ey);
          K[c](i, j) += w * kn;
          S[c](i, j) += w * phi;
        }
      }
    }
  }
}

/// The potentials at the centroids of the sources that give the normal velocities `rhs`.
template <class Scalar>
Eigen::MatrixXcd solve(const Eigen::Matrix<Scalar, -1, -1>& K, const Eigen::Matrix<Scalar, -1, -1>& S, const GreenFunction& g,
                       const Eigen::MatrixXcd& normals) {
  using M = Eigen::Matrix<Scalar, -1, -1>;
  const Eigen::PartialPivLU<M> lu(K);
  const double rc = lu.rcond();
  if (!(rc > 1e-14))
    throw NumericalError("panel solve (" + g.name() + "): the influence matrix of " + std::to_string(K.rows()) +
                         " panels is singular (reciprocal condition " + std::to_string(rc) + ")");
  M sigma;
  if constexpr (std::is_same_v<Scalar, double>) {
    sigma = lu.solve(normals.real());
  } else {
    sigma = lu.solve(normals);
  }
  const M phi = S * sigma;
  return phi.template cast<std::complex<double>>();
}

/// The incident waves of unit amplitude (WAMIT: phi_0 = i g / omega e^{Kz} e^{-iK (x cos b + y sin b)},
/// in depth h cosh K(z + h) / cosh Kh for e^{Kz}, K tanh Kh = omega^2 / g;
/// the elevation e^{i omega t} at the origin, travelling towards b) at the centroids of one image
/// of the panels (column per heading): phi_0 and d phi_0 / dn.
struct Incident {
  Eigen::MatrixXcd phi, dn;
};

Incident incident_waves(const IncidentWaves& w, const Image& im, const std::vector<PanelGeometry>& p) {
  const auto n = static_cast<Eigen::Index>(p.size());
  const auto nh = static_cast<Eigen::Index>(w.headings_rad.size());
  const double nu = w.omega * w.omega / w.gravity, d = w.depth;
  const bool finite = std::isfinite(d);
  const double K = finite ? propagating_wavenumber(nu, d) : nu;
  Incident in{Eigen::MatrixXcd(n, nh), Eigen::MatrixXcd(n, nh)};
  const std::complex<double> I(0.0, 1.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 x(im.sx * p[i].centroid.x(), im.sy * p[i].centroid.y(), p[i].centroid.z());
    const Vec3 nn(im.sx * p[i].normal.x(), im.sy * p[i].normal.y(), p[i].normal.z());
    // cosh K(z + h) / cosh Kh = e^{Kz} (1 + e^{-2K(z + h)}) / (1 + e^{-2Kh}) and its z derivative over K
    // (the sinh ratio), without overflow; e^{Kz} in deep water.
    double vert = std::exp(K * x.z()), dvert = vert;
    if (finite) {
      const double a = std::exp(-2.0 * K * (x.z() + d)), b = 1.0 + std::exp(-2.0 * K * d);
      dvert = vert * (1.0 - a) / b;
      vert = vert * (1.0 + a) / b;
    }
    for (Eigen::Index h = 0; h < nh; ++h) {
      const double b = w.headings_rad[static_cast<std::size_t>(h)], c = std::cos(b), sn = std::sin(b);
      const std::complex<double> e = I * (w.gravity / w.omega) * std::exp(-I * K * (x.x() * c + x.y() * sn));
      const std::complex<double> phi0 = e * vert;
      in.phi(i, h) = phi0;
      in.dn(i, h) = phi0 * (-I * K * c * nn.x() - I * K * sn * nn.y()) + e * K * dvert * nn.z();
    }
  }
  return in;
}

/// X_i = i omega rho integral (phi_0 + phi_7) n_i dS over the whole surface (the force on the body,
/// -integral p n dS with p = -i omega rho phi), and Haskind's i omega rho integral (phi_0 n_i -
/// phi_i d phi_0 / dn) dS from the radiation potentials (Newman 1977, Marine Hydrodynamics,
/// §6.18): on an image the generalised normal and the radiation potential of mode i take its
/// class's weight.
void excitation(const IncidentWaves& w, const RigidModeOptions& opt, const std::vector<PanelGeometry>& p,
                const Eigen::MatrixXd& normals, const std::vector<Image>& images, const std::vector<Incident>& incident,
                const std::vector<Eigen::MatrixXcd>& scattered, RigidModeSolution& s) {
  const auto n = static_cast<Eigen::Index>(p.size());
  const std::size_t nh = w.headings_rad.size();
  const std::complex<double> f = std::complex<double>(0.0, w.omega * opt.density);
  s.excitation.assign(nh, Vec6c::Zero());
  s.haskind.assign(nh, Vec6c::Zero());
  for (std::size_t k = 0; k < images.size(); ++k)
    for (int m = 0; m < 6; ++m) {
      const double wm = (images[k].sx < 0 ? kParity[m][0] : 1) * (images[k].sy < 0 ? kParity[m][1] : 1);
      for (std::size_t h = 0; h < nh; ++h) {
        const auto hh = static_cast<Eigen::Index>(h);
        std::complex<double> direct = 0.0, haskind = 0.0;
        for (Eigen::Index i = 0; i < n; ++i) {
          const double nm = wm * normals(i, m) * p[i].area;
          direct += (incident[k].phi(i, hh) + scattered[k](i, hh)) * nm;
          haskind += incident[k].phi(i, hh) * nm - wm * s.potential(i, m) * incident[k].dn(i, hh) * p[i].area;
        }
        s.excitation[h](m) += f * direct;
        s.haskind[h](m) += f * haskind;
      }
    }
}

}  // namespace

namespace {

/// The irregular frequencies (John 1950) are the eigenvalues of the interior problem of the
/// sources' potential: Laplace's equation inside the body, phi = 0 on its wetted surface, dphi/dz
/// = nu phi on the interior free surface. With sources sigma also on that lid, the condition there
/// is replaced by dphi/dz = -nu phi (from below), whose interior problem has none (Green's
/// identity: int |grad phi|^2 = -nu int_lid phi^2), and the exterior problem is unchanged. On
/// the lid dphi/dz - nu phi = 4 pi sigma (the sources' jump: G satisfies the free-surface
/// condition off the source, its 1/r + 1/r' = 2/r there), so the lid's equation is
/// phi + (2 pi / nu) sigma = 0. (A Dirichlet lid, phi = 0, also removes them but leaves the
/// interior potential discontinuous at the waterline, and its sources singular there.)
///
/// The lid's panels (the mesh's own, in the symmetry used, or generated from the waterline) added
/// to the body's `p` (and `given`).
void add_irregular_lid(const PanelMesh& mesh, const PanelMesh& wet, const GreenFunction& g, std::vector<PanelGeometry>& p,
                       std::vector<Panel>& given) {
  if (!(g.free_surface_nu() > 0.0))
    throw InputError("panel solve (" + g.name() + "): the irregular-frequency lid needs a finite frequency (the wave Green function)");
  // The mesh's own lid panels (in the symmetry used), or a lid generated from the waterline.
  PanelMesh own = mesh;
  own.panels.clear();
  for (const Panel& x : mesh.panels)
    if (is_lid_panel(x)) own.panels.push_back(x);
  if (!own.panels.empty() && (mesh.symmetric_x != wet.symmetric_x || mesh.symmetric_y != wet.symmetric_y)) {
    own = unfold_symmetry(own);
    own.symmetric_x = own.symmetric_y = false;
  }
  const PanelMesh lid = own.panels.empty() ? waterline_lid(wet) : own;
  for (const Panel& x : lid.panels) {
    PanelGeometry q = panel_geometry(x);
    if (q.n >= 3 && q.area > 0.0) p.push_back(q), given.push_back(x);
  }
}

/// The modes' parity classes under the symmetry used (one class without symmetry), and each
/// class's modes.
void parity_classes(bool use_x, bool use_y, std::vector<ParityClass>& classes, std::vector<std::vector<int>>& modes) {
  std::array<bool, 6> done{};
  for (int m = 0; m < 6; ++m) {
    if (done[m]) continue;
    const int ex = use_x ? kParity[m][0] : 1, ey = use_y ? kParity[m][1] : 1;
    std::vector<int> cls;
    for (int k = m; k < 6; ++k)
      if ((use_x ? kParity[k][0] : 1) == ex && (use_y ? kParity[k][1] : 1) == ey) cls.push_back(k), done[k] = true;
    classes.push_back({ex, ey});
    modes.push_back(cls);
  }
}

}  // namespace

RigidModeSolution solve_rigid_modes(const PanelMesh& mesh, const GreenFunction& g, const RigidModeOptions& opt,
                                    const IncidentWaves* waves) {
  PanelMesh wet = wetted_part(mesh);
  // The planes of symmetry are used when the rotations are about a point on them; else unfolded.
  const bool use_x = wet.symmetric_x && opt.reference.x() == 0.0, use_y = wet.symmetric_y && opt.reference.y() == 0.0;
  if ((wet.symmetric_x && !use_x) || (wet.symmetric_y && !use_y)) {
    wet = unfold_symmetry(wet);
    wet.symmetric_x = wet.symmetric_y = false;
  }
  std::vector<Panel> given;
  std::vector<PanelGeometry> p;
  for (const Panel& x : wet.panels) {
    PanelGeometry q = panel_geometry(x);
    if (q.n >= 3 && q.area > 0.0) p.push_back(q), given.push_back(x);
  }
  if (p.empty()) throw InputError((mesh.source.empty() ? std::string("mesh") : mesh.source) + ": no wetted panel to solve for");
  const std::size_t nb = p.size();
  if (opt.irregular_lid) add_irregular_lid(mesh, wet, g, p, given);
  std::vector<Image> images;
  for (int sy : {1, -1})
    for (int sx : {1, -1}) {
      if ((sx < 0 && !use_x) || (sy < 0 && !use_y)) continue;
      Image im{sx, sy, {}};
      if (sx > 0 && sy > 0) {
        im.panels = p;
      } else {
        for (const Panel& x : given) im.panels.push_back(panel_geometry(reflect(x, sx, sy)));
      }
      images.push_back(std::move(im));
    }
  const auto n = static_cast<Eigen::Index>(p.size());
  Eigen::MatrixXd normals(n, 6);  // the generalised normals (n, (x - x_ref) x n)
  normals.setZero();  // the lid's rows stay zero: phi = 0 there in every problem
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(nb); ++i) {
    normals.block<1, 3>(i, 0) = p[i].normal.transpose();
    normals.block<1, 3>(i, 3) = (p[i].centroid - opt.reference).cross(p[i].normal).transpose();
  }
  RigidModeSolution s;
  s.panels = nb * images.size();
  s.potential.resize(n, 6);
  // The incident waves at each image of each panel, and the scattered potential there (summed
  // over the classes).
  if (waves && g.real_valued()) throw InputError("panel solve: diffraction needs the wave Green function");
  const auto nh = waves ? static_cast<Eigen::Index>(waves->headings_rad.size()) : 0;
  std::vector<Incident> incident;
  std::vector<Eigen::MatrixXcd> scattered;
  for (const Image& im : images) {
    incident.push_back(waves ? incident_waves(*waves, im, p) : Incident{});
    if (waves) {
      incident.back().phi.bottomRows(n - static_cast<Eigen::Index>(nb)).setZero();
      incident.back().dn.bottomRows(n - static_cast<Eigen::Index>(nb)).setZero();
    }
    scattered.push_back(Eigen::MatrixXcd::Zero(n, nh));
  }
  // The parity classes of the modes (one without symmetry) and their modes.
  std::vector<ParityClass> classes;
  std::vector<std::vector<int>> modes;
  parity_classes(use_x, use_y, classes, modes);
  std::vector<Eigen::MatrixXd> Kr, Sr;
  std::vector<Eigen::MatrixXcd> Kc, Sc;
  if (g.real_valued()) {
    assemble<double>(p, nb, images, classes, g, Kr, Sr);
  } else {
    assemble<std::complex<double>>(p, nb, images, classes, g, Kc, Sc);
  }
  // One solve per parity class.
  for (std::size_t ci = 0; ci < classes.size(); ++ci) {
    const int ex = classes[ci].ex, ey = classes[ci].ey;
    const std::vector<int>& cls = modes[ci];
    const auto nc = static_cast<Eigen::Index>(cls.size());
    Eigen::MatrixXcd rhs(n, nc + nh);
    for (Eigen::Index c = 0; c < nc; ++c) rhs.col(c) = normals.col(cls[static_cast<std::size_t>(c)]).cast<std::complex<double>>();
    // The diffraction problems' part of this class: (1/N) sum over the images of w v(image).
    for (Eigen::Index h = 0; h < nh; ++h) {
      rhs.col(nc + h).setZero();
      for (std::size_t k = 0; k < images.size(); ++k)
        rhs.col(nc + h) += weight(images[k], ex, ey) / static_cast<double>(images.size()) * incident[k].dn.col(h);
      rhs.col(nc + h) = -rhs.col(nc + h);  // d phi_7 / dn = -d phi_0 / dn
    }
    const Eigen::MatrixXcd phi = g.real_valued() ? solve<double>(Kr[ci], Sr[ci], g, rhs) : solve<std::complex<double>>(Kc[ci], Sc[ci], g, rhs);
    if (g.real_valued()) Kr[ci].resize(0, 0), Sr[ci].resize(0, 0);  // the memory back
    else Kc[ci].resize(0, 0), Sc[ci].resize(0, 0);
    for (Eigen::Index c = 0; c < nc; ++c) s.potential.col(cls[static_cast<std::size_t>(c)]) = phi.col(c);
    for (std::size_t k = 0; k < images.size(); ++k)
      scattered[k] += weight(images[k], ex, ey) * phi.rightCols(nh);
  }
  if (nh > 0) excitation(*waves, opt, p, normals, images, incident, scattered, s);
  // A_ab = -rho integral phi_b n_a dS over the whole surface: the given part times the number of
  // images when a and b have the same parity (phi_b n_a even), zero otherwise.
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const bool same = (!use_x || kParity[a][0] == kParity[b][0]) && (!use_y || kParity[a][1] == kParity[b][1]);
      if (!same) continue;
      std::complex<double> sum = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) sum += s.potential(i, b) * normals(i, a) * p[i].area;
      s.pressure_integral(a, b) = -opt.density * static_cast<double>(images.size()) * sum;
      s.added_mass(a, b) = s.pressure_integral(a, b).real();
    }
  s.potential.conservativeResize(static_cast<Eigen::Index>(nb), 6);  // the body's panels only
  return s;
}

Mat6 limit_added_mass(const PanelMesh& mesh, FreeSurface fs, const RigidModeOptions& opt, double depth) {
  return solve_rigid_modes(mesh, RankineGreenFunction(fs, 5.0, depth), opt).added_mass;
}

}  // namespace fowt::panel
