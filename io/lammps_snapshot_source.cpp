// LAMMPS dumps -> Snapshot. dump local forces are the pair force on patom1 (for granular
// pair styles fx fy fz is its normal part and p1 p2 p3 its tangential part); their sum is
// split again by projection on the contact normal n = (x_i - x_j)/|x_i - x_j| (nearest
// periodic image), so the normal/tangential split is crater's whatever the pair style.
#include "io/lammps_snapshot_source.hpp"

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "sim/scene.hpp"

namespace crater {

namespace {

constexpr const char* kCustomColumns = "dump custom needs id type x y z vx vy vz radius";
constexpr const char* kLocalColumns =
    "dump local needs c_pp[1] c_pp[2] c_pl[1] c_pl[2] c_pl[3] c_pl[4] from compute pp all property/local patom1 patom2 "
    "and compute pl all pair/local dist fx fy fz";

// A particle is the intruder when its radius is at least this many times the smallest:
// the study's intruder is 10 D_p, polydisperse beds stay well below 4.
constexpr double kIntruderRadiusRatio = 4.0;

}  // namespace

LammpsSnapshotSource::LammpsSnapshotSource(const std::string& custom_dump, const std::string& local_dump) : custom_(custom_dump) {
  if (custom_.frame_count() == 0) throw InputError(custom_dump + ": no frames (no ITEM: TIMESTEP)");
  // Check the columns now, so a bad dump fails at open, naming the column.
  for (const char* name : {"id", "type", "x", "y", "z", "vx", "vy", "vz", "radius"}) custom_.column(0, name, kCustomColumns);
  if (local_dump.empty()) {
    for (std::size_t f = 0; f < custom_.frame_count(); ++f) frames_.push_back({f, -1});
  } else {
    pair_with_local_dump(local_dump);
  }
  // The reference of the displacements: the first frame rendered.
  const Snapshot first = read_frame(frames_.front().custom, -1);
  first_position_.reserve(first.id.size());
  for (std::size_t i = 0; i < first.id.size(); ++i)
    first_position_.emplace(first.id[i], std::array<double, 3>{first.position[3 * i], first.position[3 * i + 1],
                                                               first.position[3 * i + 2]});
}

std::string LammpsSnapshotSource::missing(const SnapshotFields& needed) const {
  if (needed.contacts && !local_)
    return "the contacts, which a dump custom does not hold: dump them too (compute pp all property/local patom1 "
           "patom2, compute pl all pair/local dist fx fy fz, dump local ... c_pp[1] c_pp[2] c_pl[1] c_pl[2] c_pl[3] "
           "c_pl[4]) and give that file with --local-dump FILE";
  if (needed.dissipation)
    return "each grain's dissipated energy, which LAMMPS does not dump: render it from a crater run (run.h5)";
  return {};
}

void LammpsSnapshotSource::pair_with_local_dump(const std::string& local_dump) {
  const std::string custom_dump = custom_.path();
  local_ = std::make_unique<LammpsDumpFile>(local_dump);
  for (const char* name : {"c_pp[1]", "c_pp[2]", "c_pl[1]", "c_pl[2]", "c_pl[3]", "c_pl[4]"}) local_->column(0, name, kLocalColumns);
  std::unordered_map<std::int64_t, std::size_t> local_by_step;
  for (std::size_t f = 0; f < local_->frame_count(); ++f) local_by_step.emplace(local_->header(f).timestep, f);
  for (std::size_t f = 0; f < custom_.frame_count(); ++f)
    if (auto it = local_by_step.find(custom_.header(f).timestep); it != local_by_step.end())
      frames_.push_back({f, static_cast<std::ptrdiff_t>(it->second)});
  if (frames_.empty())
    throw InputError(local_dump + ": no timestep in common with " + custom_dump + " (dump both at the same interval)");
}

Snapshot LammpsSnapshotSource::read(std::size_t frame) const {
  if (frame >= frames_.size())
    throw InputError(custom_.path() + ": frame " + std::to_string(frame) + " requested, the dumps have " + std::to_string(frames_.size()));
  Snapshot s = read_frame(frames_[frame].custom, frames_[frame].local);
  const std::size_t n = s.particle_count();
  s.displacement.assign(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = first_position_.find(s.id[i]);
    if (it == first_position_.end()) continue;  // an atom the first frame did not have: no displacement
    for (int a = 0; a < 3; ++a) s.displacement[3 * i + a] = s.nearest_image(a, s.position[3 * i + a] - it->second[a]);
  }
  return s;
}

namespace {
// A dump's id column as LAMMPS writes it: a positive integer (a double holds every one up to 2^53).
std::int64_t atom_id(double v, const std::string& path, std::size_t line) {
  if (!whole_number_at_least(v, 1)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    throw InputError(path + ": line " + std::to_string(line) + ": atom id " + buf + " is not a positive integer");
  }
  return static_cast<std::int64_t>(v);
}
}  // namespace

Snapshot LammpsSnapshotSource::read_frame(std::size_t f, std::ptrdiff_t local) const {
  const LammpsDumpFrameHeader& h = custom_.header(f);
  auto col = [&](const char* name) { return custom_.column(f, name, kCustomColumns); };
  const std::size_t c_id = col("id"), c_x = col("x"), c_y = col("y"), c_z = col("z"), c_vx = col("vx"), c_vy = col("vy"),
                    c_vz = col("vz"), c_radius = col("radius");
  const bool has_omega = custom_.has_column(f, "omegax") && custom_.has_column(f, "omegay") && custom_.has_column(f, "omegaz");
  const bool has_mass = custom_.has_column(f, "mass");
  const std::size_t c_mass = has_mass ? col("mass") : 0;
  const std::vector<double> table = custom_.read_table(f);
  const std::size_t width = h.columns.size(), n = h.rows;

  Snapshot s;
  s.step = h.timestep;
  s.time = h.time;
  s.box_lo = h.box_lo;
  s.box_hi = h.box_hi;
  s.periodic = h.periodic;
  s.id.resize(n);
  s.radius.resize(n);
  s.position.resize(3 * n);
  s.velocity.resize(3 * n);
  if (has_omega) s.omega.resize(3 * n);
  if (has_mass) s.mass.resize(n);
  // 2D when every grain lies in one z plane and none moves along z (LAMMPS enforce2d).
  bool flat = true;
  double smallest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double* row = &table[i * width];
    s.id[i] = atom_id(row[c_id], custom_.path(), h.data_line + i);
    s.radius[i] = row[c_radius];
    const double p[3] = {row[c_x], row[c_y], row[c_z]}, v[3] = {row[c_vx], row[c_vy], row[c_vz]};
    for (int a = 0; a < 3; ++a) {
      s.position[3 * i + a] = p[a];
      s.velocity[3 * i + a] = v[a];
    }
    flat = flat && p[2] == table[c_z] && v[2] == 0.0;
    if (has_mass) s.mass[i] = row[c_mass];
    if (i == 0 || s.radius[i] < smallest) smallest = s.radius[i];
  }
  if (has_omega) {
    const std::size_t c_w[3] = {col("omegax"), col("omegay"), col("omegaz")};
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) s.omega[3 * i + a] = table[i * width + c_w[a]];
  }
  s.dimension = flat ? 2 : 3;
  s.kind.assign(n, ParticleKind::grain);
  for (std::size_t i = 0; i < n; ++i)
    if (s.radius[i] >= kIntruderRadiusRatio * smallest) s.kind[i] = ParticleKind::intruder;
  if (local >= 0) read_contacts(static_cast<std::size_t>(local), s);
  return s;
}

void LammpsSnapshotSource::read_contacts(std::size_t lf, Snapshot& s) const {
  const LammpsDumpFrameHeader& h = local_->header(lf);
  auto col = [&](const char* name) { return local_->column(lf, name, kLocalColumns); };
  const std::size_t c_i = col("c_pp[1]"), c_j = col("c_pp[2]"), c_dist = col("c_pl[1]");
  const std::size_t c_f[3] = {col("c_pl[2]"), col("c_pl[3]"), col("c_pl[4]")};
  const bool has_tangential = local_->has_column(lf, "c_pl[5]") && local_->has_column(lf, "c_pl[6]") && local_->has_column(lf, "c_pl[7]");
  const std::size_t c_t[3] = {has_tangential ? col("c_pl[5]") : 0, has_tangential ? col("c_pl[6]") : 0,
                              has_tangential ? col("c_pl[7]") : 0};
  const std::vector<double> table = local_->read_table(lf);
  const std::size_t width = h.columns.size();

  std::unordered_map<std::int64_t, std::int32_t> index_of;
  index_of.reserve(s.id.size());
  for (std::size_t i = 0; i < s.id.size(); ++i) index_of.emplace(s.id[i], static_cast<std::int32_t>(i));
  auto index = [&](double id, std::size_t row) {
    const auto it = index_of.find(atom_id(id, local_->path(), h.data_line + row));
    if (it == index_of.end())
      throw InputError(local_->path() + ": line " + std::to_string(h.data_line + row) + ": atom id " + std::to_string(static_cast<long long>(id)) +
                       " is not in the dump custom frame of timestep " + std::to_string(h.timestep));
    return it->second;
  };
  s.contact_i.reserve(h.rows);
  s.contact_j.reserve(h.rows);
  s.force_normal.reserve(3 * h.rows);
  s.force_tangential.reserve(3 * h.rows);
  s.overlap.reserve(h.rows);
  s.sliding.reserve(h.rows);
  for (std::size_t r = 0; r < h.rows; ++r) {
    const double* row = &table[r * width];
    const std::int32_t i = index(row[c_i], r), j = index(row[c_j], r);
    const double dist = row[c_dist], overlap = s.radius[i] + s.radius[j] - dist;
    if (overlap <= 0) continue;  // a neighbour pair within the cutoff, not touching
    double d[3], f[3];
    for (int a = 0; a < 3; ++a) {
      d[a] = s.nearest_image(a, s.position[3 * i + a] - s.position[3 * j + a]);
      f[a] = row[c_f[a]] + (has_tangential ? row[c_t[a]] : 0.0);
    }
    const double r_ij = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double nx = d[0] / r_ij, ny = d[1] / r_ij, nz = d[2] / r_ij;
    const double f_n = f[0] * nx + f[1] * ny + f[2] * nz;
    s.contact_i.push_back(i);
    s.contact_j.push_back(j);
    s.force_normal.insert(s.force_normal.end(), {f_n * nx, f_n * ny, f_n * nz});
    s.force_tangential.insert(s.force_tangential.end(), {f[0] - f_n * nx, f[1] - f_n * ny, f[2] - f_n * nz});
    s.overlap.push_back(overlap);
    s.sliding.push_back(0);  // not in the dump
  }
}

}  // namespace crater
