#include "analysis/fabric_tensor.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace crater::analysis {
namespace {

struct Bin {
  double force_sum = 0;
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
};

int bin_index_2d(const Eigen::Vector3d& n, int count) {
  double theta = std::atan2(n.y(), n.x());
  if (theta < 0) theta += 2 * M_PI;
  int k = static_cast<int>(theta / (2 * M_PI) * count);
  return std::min(k, count - 1);
}

int bin_index_3d(const Eigen::Vector3d& n, int polar, int azimuthal) {
  // Bands uniform in cos(psi) have equal solid angle, so every bin weighs the same in xi.
  int band = static_cast<int>((n.z() + 1.0) / 2.0 * polar);
  band = std::clamp(band, 0, polar - 1);
  double phi = std::atan2(n.y(), n.x());
  if (phi < 0) phi += 2 * M_PI;
  int sector = std::min(static_cast<int>(phi / (2 * M_PI) * azimuthal), azimuthal - 1);
  return band * azimuthal + sector;
}

}  // namespace

Anisotropy force_anisotropy(const std::vector<ContactNormalForce>& contacts, int dimension,
                            const OrientationBins& bins) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("force_anisotropy: dimension must be 2 or 3");
  const int bin_count = dimension == 2 ? bins.count_2d : bins.polar_3d * bins.azimuthal_3d;
  if (bin_count < 4) throw std::invalid_argument("force_anisotropy: too few orientation bins");
  std::vector<Bin> grid(bin_count);
  Anisotropy out;
  for (const auto& c : contacts) {
    Eigen::Vector3d n(c.normal[0], c.normal[1], dimension == 2 ? 0.0 : c.normal[2]);
    const double len = n.norm();
    if (!(len > 0)) continue;
    n /= len;
    ++out.contacts;
    for (double sign : {1.0, -1.0}) {  // count each contact with n and -n
      const Eigen::Vector3d m = sign * n;
      Bin& b = grid[dimension == 2 ? bin_index_2d(m, bin_count) : bin_index_3d(m, bins.polar_3d, bins.azimuthal_3d)];
      b.force_sum += c.force;
      b.normal_sum += m;
      ++b.count;
    }
  }
  Eigen::Matrix3d xi = Eigen::Matrix3d::Zero();
  for (const Bin& b : grid) {
    if (b.count == 0) continue;
    ++out.bins_used;
    const double norm = b.normal_sum.norm();
    if (!(norm > 0)) continue;
    const Eigen::Vector3d n = b.normal_sum / norm;  // mean orientation of the bin
    xi += (b.force_sum / b.count) * n * n.transpose();
  }
  xi /= bin_count;
  const double trace = xi.trace();
  if (!(std::fabs(trace) > 0)) throw std::invalid_argument("force_anisotropy: no contact carries normal force");
  const double scale = dimension == 2 ? 4.0 : 7.5;  // see the header: fbar = f0 (1 + A:nn)
  Eigen::Matrix3d deviator = xi;
  if (dimension == 2) {
    deviator.topLeftCorner<2, 2>() -= (trace / 2) * Eigen::Matrix2d::Identity();
  } else {
    deviator -= (trace / 3) * Eigen::Matrix3d::Identity();
  }
  const Eigen::Matrix3d a = scale * deviator / trace;
  if (dimension == 2) {
    // The 2x2 block of A is a_n [[cos 2t, sin 2t], [sin 2t, -cos 2t]]: closed form, which is
    // the study's formula and has no eigenvector ambiguity when a_n -> 0.
    out.a_n = std::sqrt(a(0, 0) * a(0, 0) + a(0, 1) * a(0, 1));
    double theta = 0.5 * std::atan2(2 * xi(0, 1), xi(0, 0) - xi(1, 1));
    if (theta < 0) theta += M_PI;
    out.theta_f_deg = theta * 180 / M_PI;
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);  // eigenvalues ascending
    out.a_n = eig.eigenvalues()(2);
    const Eigen::Vector3d principal = eig.eigenvectors().col(2);
    out.theta_f_deg = std::asin(std::min(1.0, std::fabs(principal.z()))) * 180 / M_PI;
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.xi[3 * r + c] = xi(r, c);
  return out;
}

std::vector<ContactNormalForce> grain_contact_forces(const Snapshot& frame) { return grain_contact_forces(frame, {}); }

std::vector<ContactNormalForce> grain_contact_forces(const Snapshot& frame, const std::vector<char>& keep) {
  if (!keep.empty() && keep.size() != frame.particle_count())
    throw std::invalid_argument("grain contacts: one flag per particle expected");
  std::vector<ContactNormalForce> out;
  const std::size_t m = frame.contact_count();
  if (frame.force_normal.size() != 3 * m) throw std::invalid_argument("frame has contacts but no normal forces");
  out.reserve(m);
  for (std::size_t c = 0; c < m; ++c) {
    const std::int32_t i = frame.contact_i[c], j = frame.contact_j[c];
    if (j == kWallIndex || i < 0 || j < 0) continue;
    if (frame.kind.size() == frame.particle_count() &&
        (frame.kind[i] == ParticleKind::intruder || frame.kind[j] == ParticleKind::intruder))
      continue;
    if (!keep.empty() && !keep[i] && !keep[j]) continue;
    std::array<double, 3> d{};
    for (int k = 0; k < 3; ++k) d[k] = frame.nearest_image(k, frame.position[3 * i + k] - frame.position[3 * j + k]);
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(r > 0)) continue;
    ContactNormalForce cf{{d[0] / r, d[1] / r, d[2] / r}, 0.0};
    for (int k = 0; k < 3; ++k) cf.force += frame.force_normal[3 * c + k] * cf.normal[k];
    out.push_back(cf);
  }
  return out;
}

}  // namespace crater::analysis
