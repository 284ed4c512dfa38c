// Scene files are TOML (toml++). Every key is checked against scene_schema.cpp: an unknown
// key names the closest valid one; a wrong type or value names the key and what is allowed.
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include "sim/data_file_intruder.hpp"
#include "sim/scene.hpp"
#include "sim/scene_schema.hpp"

namespace crater {
namespace {

std::string closest(std::string_view word, const std::vector<std::string_view>& options) {
  std::string best;
  std::size_t best_d = 1000;
  for (auto o : options) {
    auto d = edit_distance(word, o);
    if (d < best_d) { best_d = d; best = std::string(o); }
  }
  return best_d <= std::max<std::size_t>(3, word.size() / 2) ? best : std::string();
}

std::string fmt_num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

class Reader {
 public:
  Reader(const toml::table& root, Scene& scene) : root_(root), scene_(scene) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(where + ": " + what);
  }
  std::string at_line(const toml::source_region& src) const {
    return scene_.path + ":" + std::to_string(src.begin.line);
  }

  // Every key of the file must be in the schema, with the right type.
  void check_keys() {
    std::vector<std::string_view> sections;
    for (const auto& k : scene_keys())
      if (sections.empty() || sections.back() != k.section) sections.push_back(k.section);
    for (auto&& [name, node] : root_) {
      std::string sec(name.str());
      bool known = std::find(sections.begin(), sections.end(), sec) != sections.end();
      if (!known && !node.is_table() && !node.is_array_of_tables()) {
        // A key = value before any [section] header: say where it belongs.
        std::string home;
        for (const auto& k : scene_keys())
          if (k.key == sec)
            home.append(home.empty() ? "it belongs in " : " or ")
                .append(k.section == "video" ? "[[" : "[")
                .append(k.section)
                .append(k.section == "video" ? "]]" : "]");
        fail(at_line(name.source()), std::string("'").append(sec).append("' is outside any section; ").append(
                                         home.empty() ? "every key belongs to a [section] (crater keys lists them)" : home));
      }
      if (!known) {
        auto c = closest(sec, sections);
        fail(at_line(name.source()), "unknown section [" + sec + "]" +
                                         (c.empty() ? "" : "; did you mean [" + c + "]?"));
      }
      if (sec == "video") {
        const auto* arr = node.as_array();
        if (!arr || !arr->is_array_of_tables())
          fail(at_line(name.source()), "[[video]] must be an array of tables: write [[video]] blocks");
        for (const auto& t : *arr) check_table("video", *t.as_table());
      } else {
        const auto* t = node.as_table();
        if (!t) fail(at_line(name.source()), "'" + sec + "' must be a table: write [" + sec + "]");
        check_table(sec, *t);
      }
    }
  }

  void check_table(const std::string& sec, const toml::table& t) {
    std::vector<std::string_view> keys;
    for (const auto& k : scene_keys())
      if (k.section == sec) keys.push_back(k.key);
    for (auto&& [name, node] : t) {
      std::string key(name.str());
      const SceneKey* spec = find_scene_key(sec, key);
      if (!spec) {
        auto c = closest(key, keys);
        fail(at_line(name.source()), "unknown key '" + key + "' in [" + sec + "]" +
                                         (c.empty() ? "" : "; did you mean '" + c + "'?"));
      }
      scene_.lines[sec + "." + key] = static_cast<int>(name.source().begin.line);
      bool ok = false;
      switch (spec->type) {
        case KeyType::number: ok = node.is_floating_point() || node.is_integer(); break;
        case KeyType::integer: ok = node.is_integer(); break;
        case KeyType::boolean: ok = node.is_boolean(); break;
        case KeyType::string: ok = node.is_string(); break;
        case KeyType::number_list: {
          const auto* a = node.as_array();
          ok = a && !a->empty();
          if (ok)
            for (const auto& e : *a) ok = ok && (e.is_floating_point() || e.is_integer());
          break;
        }
        case KeyType::table_list: ok = node.is_array_of_tables(); break;
      }
      if (!ok)
        fail(at_line(name.source()), "[" + sec + "] " + key + " must be " +
                                         std::string(key_type_name(spec->type)) + " (" +
                                         std::string(spec->allowed) + ")");
    }
  }

  const toml::table* section(const char* sec) const { return root_[sec].as_table(); }

  std::optional<double> number(const toml::table* t, const char* key, const char* sec, const char*) const {
    if (!t) return std::nullopt;
    const auto* n = t->get(key);
    if (!n) return std::nullopt;
    double v = n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
    if (!std::isfinite(v)) fail(scene_.where(sec, key) + " = " + fmt_num(v), "must be finite");
    return v;
  }
  std::optional<std::int64_t> integer(const toml::table* t, const char* key) const {
    if (!t) return std::nullopt;
    const auto* n = t->get(key);
    if (!n) return std::nullopt;
    return n->as_integer()->get();
  }
  std::optional<bool> boolean(const toml::table* t, const char* key) const {
    if (!t) return std::nullopt;
    const auto* n = t->get(key);
    if (!n) return std::nullopt;
    return n->as_boolean()->get();
  }
  std::optional<std::string> string(const toml::table* t, const char* key) const {
    if (!t) return std::nullopt;
    const auto* n = t->get(key);
    if (!n) return std::nullopt;
    return n->as_string()->get();
  }
  std::vector<double> numbers(const toml::table* t, const char* key) const {
    std::vector<double> out;
    if (!t) return out;
    const auto* a = t->get_as<toml::array>(key);
    if (!a) return out;
    for (const auto& e : *a)
      out.push_back(e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get());
    return out;
  }

 private:
  const toml::table& root_;
  Scene& scene_;
};

// Range checks: one line naming the key, its value and what is allowed.
struct Checker {
  const Scene& s;
  [[noreturn]] void fail(const char* sec, const char* key, const std::string& value, const std::string& what) const {
    throw InputError(s.where(sec, key) + " = " + value + ": " + what);
  }
  void positive(const char* sec, const char* key, double v) const {
    if (!(v > 0)) fail(sec, key, fmt_num(v), "must be > 0");
  }
  void non_negative(const char* sec, const char* key, double v) const {
    if (!(v >= 0)) fail(sec, key, fmt_num(v), "must be >= 0");
  }
  void in_range(const char* sec, const char* key, double v, double lo, double hi, bool lo_open, const std::string& text) const {
    bool ok = (lo_open ? v > lo : v >= lo) && v <= hi;
    if (!ok) fail(sec, key, fmt_num(v), "must be in " + text);
  }
};

// [intruder] position or velocity: [x, y] in 2D, [x, y, z] in 3D (z = 0 in 2D).
std::optional<std::array<double, 3>> launch_vector(const Reader& r, const Checker& c, const toml::table* t, const char* key) {
  const std::vector<double> v = r.numbers(t, key);
  if (v.empty()) return std::nullopt;
  const int dim = c.s.dimension;
  if (static_cast<int>(v.size()) != dim)
    c.fail("intruder", key, std::to_string(v.size()) + " values", std::string("must have ") + (dim == 2 ? "2 (x, y)" : "3 (x, y, z)") +
                                                                      " in a " + std::to_string(dim) + "D scene");
  std::array<double, 3> out{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    if (!std::isfinite(v[d])) c.fail("intruder", key, fmt_num(v[d]), "must be finite");
    out[d] = v[d];
  }
  return out;
}

void read_scene(Reader& r, Scene& s) {
  Checker c{s};
  auto* sc = r.section("scene");
  if (!sc || !r.integer(sc, "dimension"))
    throw InputError(s.path + ": [scene] dimension is required (2 or 3)");
  s.dimension = static_cast<int>(*r.integer(sc, "dimension"));
  if (s.dimension != 2 && s.dimension != 3)
    c.fail("scene", "dimension", std::to_string(s.dimension), "must be 2 or 3");
  s.name = r.string(sc, "name").value_or(std::filesystem::path(s.path).stem().string());

  // grains
  auto* g = r.section("grains");
  if (!g) throw InputError(s.path + ": [grains] section is required (count, diameters)");
  if (!r.integer(g, "count")) throw InputError(s.where("grains", "") + ": [grains] count is required");
  s.grains.count = *r.integer(g, "count");
  if (s.grains.count < 1 || s.grains.count > 100000000)
    c.fail("grains", "count", std::to_string(s.grains.count), "must be in 1 to 10^8");
  s.grains.diameters = r.numbers(g, "diameters");
  if (s.grains.diameters.empty()) throw InputError(s.where("grains", "") + ": [grains] diameters is required");
  for (double d : s.grains.diameters)
    if (!(d > 0)) c.fail("grains", "diameters", fmt_num(d), "every diameter must be > 0 (m)");
  s.grains.fractions = r.numbers(g, "fractions");
  if (s.grains.fractions.empty())
    s.grains.fractions.assign(s.grains.diameters.size(), 1.0 / static_cast<double>(s.grains.diameters.size()));
  if (s.grains.fractions.size() != s.grains.diameters.size())
    c.fail("grains", "fractions", std::to_string(s.grains.fractions.size()) + " values",
           "must have one fraction per diameter (" + std::to_string(s.grains.diameters.size()) + ")");
  double fsum = 0;
  for (double f : s.grains.fractions) {
    if (!(f > 0 && f <= 1)) c.fail("grains", "fractions", fmt_num(f), "each fraction must be in (0, 1]");
    fsum += f;
  }
  if (std::abs(fsum - 1.0) > 1e-9) c.fail("grains", "fractions", "sum " + fmt_num(fsum), "fractions must sum to 1");
  s.grains.density = r.number(g, "density", "grains", "density");
  s.grains.mass_smallest = r.number(g, "mass_smallest", "grains", "mass_smallest");
  s.grains.mass_per_area_smallest = r.number(g, "mass_per_area_smallest", "grains", "mass_per_area_smallest");
  {
    const int given = !!s.grains.density + !!s.grains.mass_smallest + !!s.grains.mass_per_area_smallest;
    if (given > 1)
      throw InputError(s.where("grains", s.grains.mass_per_area_smallest ? "mass_per_area_smallest" : "mass_smallest") +
                       ": give one of density, mass_smallest and mass_per_area_smallest, not several");
    if (given == 0)
      throw InputError(s.where("grains", "") +
                       ": [grains] needs density (kg/m^3), mass_smallest (kg) or mass_per_area_smallest (kg/m^2, the study's m_g)");
  }
  if (s.grains.density) c.positive("grains", "density", *s.grains.density);
  if (s.grains.mass_smallest) c.positive("grains", "mass_smallest", *s.grains.mass_smallest);
  if (s.grains.mass_per_area_smallest) c.positive("grains", "mass_per_area_smallest", *s.grains.mass_per_area_smallest);
  if (auto mm = r.string(g, "mass_model")) {
    if (*mm == "sphere") s.grains.mass_model = MassModel::sphere;
    else if (*mm == "disc") s.grains.mass_model = MassModel::disc;
    else c.fail("grains", "mass_model", "\"" + *mm + "\"", "must be \"sphere\" or \"disc\"");
    if (s.dimension == 3 && s.grains.mass_model == MassModel::disc)
      c.fail("grains", "mass_model", "\"disc\"", "disc is for 2D scenes only; 3D grains are spheres");
  }
  if (auto seed = r.integer(g, "seed")) {
    if (*seed < 0) c.fail("grains", "seed", std::to_string(*seed), "must be >= 0");
    s.grains.seed = static_cast<std::uint64_t>(*seed);
  }
  double dmax = *std::max_element(s.grains.diameters.begin(), s.grains.diameters.end());

  // box
  auto* b = r.section("box");
  if (!b) throw InputError(s.path + ": [box] section is required (width, height)");
  auto need = [&](const char* key) {
    auto v = r.number(b, key, "box", key);
    if (!v) throw InputError(s.where("box", "") + ": [box] " + key + " is required (m)");
    if (!(*v > dmax)) c.fail("box", key, fmt_num(*v), "must exceed the largest grain diameter " + fmt_num(dmax) + " m");
    return *v;
  };
  s.box.width = need("width");
  s.box.height = need("height");
  if (s.dimension == 3) s.box.depth = need("depth");
  else if (r.number(b, "depth", "box", "depth"))
    throw InputError(s.where("box", "depth") + ": depth is for 3D scenes only");
  s.box.periodic_x = r.boolean(b, "periodic_x").value_or(true);
  s.box.periodic_y = r.boolean(b, "periodic_y").value_or(true);
  if (s.dimension == 2 && r.boolean(b, "periodic_y"))
    throw InputError(s.where("box", "periodic_y") + ": periodic_y is for 3D scenes only (2D is periodic in x only)");

  // contact
  auto* ct = r.section("contact");
  if (!ct) throw InputError(s.path + ": [contact] section is required (k_n, ...)");
  if (auto law = r.string(ct, "law")) {
    if (*law == "hooke") s.contact.law = ContactLaw::hooke;
    else if (*law == "hertz") s.contact.law = ContactLaw::hertz;
    else c.fail("contact", "law", "\"" + *law + "\"", "must be \"hooke\" or \"hertz\"");
  }
  auto kn = r.number(ct, "k_n", "contact", "k_n");
  if (!kn) throw InputError(s.where("contact", "") + ": [contact] k_n is required");
  c.positive("contact", "k_n", *kn);
  s.contact.k_n = *kn;
  auto kt = r.number(ct, "k_t", "contact", "k_t");
  auto ktr = r.number(ct, "k_t_over_k_n", "contact", "k_t_over_k_n");
  if (kt && ktr) throw InputError(s.where("contact", "k_t_over_k_n") + ": give k_t or k_t_over_k_n, not both");
  if (kt) { c.non_negative("contact", "k_t", *kt); s.contact.k_t = *kt; }
  else if (ktr) { c.non_negative("contact", "k_t_over_k_n", *ktr); s.contact.k_t = *ktr * s.contact.k_n; }
  else s.contact.k_t = s.contact.k_n * 2.0 / 7.0;
  auto gn = r.number(ct, "gamma_n", "contact", "gamma_n");
  auto e = r.number(ct, "restitution", "contact", "restitution");
  if (gn && e) throw InputError(s.where("contact", "restitution") + ": give gamma_n or restitution, not both");
  if (!gn && !e) throw InputError(s.where("contact", "") + ": [contact] needs gamma_n or restitution");
  if (gn) { c.non_negative("contact", "gamma_n", *gn); s.contact.gamma_n = *gn; s.contact.gamma_n_given = true; }
  if (e) { c.in_range("contact", "restitution", *e, 0.0, 1.0, true, "(0, 1]"); s.contact.restitution = e; }
  auto gt = r.number(ct, "gamma_t", "contact", "gamma_t");
  auto gtr = r.number(ct, "gamma_t_over_gamma_n", "contact", "gamma_t_over_gamma_n");
  if (gt && gtr) throw InputError(s.where("contact", "gamma_t_over_gamma_n") + ": give gamma_t or gamma_t_over_gamma_n, not both");
  if (gt) c.non_negative("contact", "gamma_t", *gt);
  if (gtr) c.non_negative("contact", "gamma_t_over_gamma_n", *gtr);
  // gamma_t may depend on a derived gamma_n: store the ratio as a negative marker.
  s.contact.gamma_t = gt ? *gt : -(gtr ? *gtr : 1.0);
  s.contact.mu = r.number(ct, "mu", "contact", "mu").value_or(0.5);
  c.non_negative("contact", "mu", s.contact.mu);
  s.contact.clip_normal_force = r.boolean(ct, "clip_normal_force").value_or(false);
  if (auto dp = r.string(ct, "dashpot")) {
    if (*dp == "half_step") s.contact.full_step_dashpot = false;
    else if (*dp == "full_step") s.contact.full_step_dashpot = true;
    else c.fail("contact", "dashpot", "\"" + *dp + "\"", "must be \"half_step\" (LAMMPS) or \"full_step\"");
  }

  // gravity
  s.gravity = r.number(r.section("gravity"), "g", "gravity", "g").value_or(9.8);
  c.non_negative("gravity", "g", s.gravity);

  // time
  auto* tm = r.section("time");
  s.time.dt = r.number(tm, "dt", "time", "dt");
  if (auto f = r.number(tm, "dt_over_tcol", "time", "dt_over_tcol")) {
    if (s.time.dt) throw InputError(s.where("time", "dt_over_tcol") + ": give dt or dt_over_tcol, not both");
    c.in_range("time", "dt_over_tcol", *f, 0.0, 0.5, true, "(0, 0.5]");
    s.time.dt_over_tcol = *f;
  }
  if (s.time.dt) c.positive("time", "dt", *s.time.dt);
  s.time.steps = r.integer(tm, "steps");
  s.time.duration = r.number(tm, "duration", "time", "duration");
  if (s.time.steps && s.time.duration) throw InputError(s.where("time", "duration") + ": give steps or duration, not both");
  if (s.time.steps && *s.time.steps < 0) c.fail("time", "steps", std::to_string(*s.time.steps), "must be >= 0");
  if (s.time.duration) c.non_negative("time", "duration", *s.time.duration);
  s.time.reference_speed = r.number(tm, "reference_speed", "time", "reference_speed");
  if (s.time.reference_speed) c.positive("time", "reference_speed", *s.time.reference_speed);
  s.time.allow_unstable = r.boolean(tm, "allow_unstable").value_or(false);

  // intruder
  if (auto* in = r.section("intruder")) {
    s.intruder.present = true;
    s.intruder.diameter = r.number(in, "diameter", "intruder", "diameter");
    if (auto f = r.number(in, "diameter_over_dp", "intruder", "diameter_over_dp")) {
      if (s.intruder.diameter) throw InputError(s.where("intruder", "diameter_over_dp") + ": give diameter or diameter_over_dp, not both");
      c.positive("intruder", "diameter_over_dp", *f);
      s.intruder.diameter_over_dp = *f;
    }
    if (s.intruder.diameter) c.positive("intruder", "diameter", *s.intruder.diameter);
    s.intruder.density = r.number(in, "density", "intruder", "density");
    if (s.intruder.density) c.positive("intruder", "density", *s.intruder.density);
    s.intruder.v0 = r.number(in, "v0", "intruder", "v0");
    s.intruder.v0_over_va = r.number(in, "v0_over_va", "intruder", "v0_over_va");
    if (s.intruder.v0 && s.intruder.v0_over_va) throw InputError(s.where("intruder", "v0_over_va") + ": give v0 or v0_over_va, not both");
    if (auto v = launch_vector(r, c, in, "velocity")) {
      if (s.intruder.v0 || s.intruder.v0_over_va)
        throw InputError(s.where("intruder", "velocity") + ": give velocity or " + (s.intruder.v0 ? "v0" : "v0_over_va") + ", not both");
      s.intruder.v0 = std::sqrt((*v)[0] * (*v)[0] + (*v)[1] * (*v)[1] + (*v)[2] * (*v)[2]);
      if (!(*s.intruder.v0 > 0)) c.fail("intruder", "velocity", "[0, ...]", "must not be all 0 (V0 = |velocity|)");
      s.intruder.velocity = v;
    }
    if (auto x = launch_vector(r, c, in, "position")) {
      if (s.lines.count("intruder.gap_over_dp"))
        throw InputError(s.where("intruder", "gap_over_dp") + ": give position or gap_over_dp, not both");
      const double extent[3] = {s.box.width, s.dimension == 3 ? s.box.depth : s.box.height, s.box.height};
      for (int d = 0; d < s.dimension; ++d)
        if (!((*x)[d] >= 0 && (*x)[d] <= extent[d]))
          c.fail("intruder", "position", fmt_num((*x)[d]) + " (" + "xyz"[d] + ")",
                 "must lie inside the box, 0 to " + fmt_num(extent[d]) + " m");
      s.intruder.position = x;
    }
    const bool from_data_file = r.section("bed") && r.section("bed")->contains("intruder_type");
    if (!s.intruder.v0 && !s.intruder.v0_over_va && !from_data_file)
      throw InputError(s.where("intruder", "") + ": [intruder] needs v0 (m/s), v0_over_va or velocity");
    if (s.intruder.v0) c.positive("intruder", "v0", *s.intruder.v0);
    if (s.intruder.v0_over_va) c.positive("intruder", "v0_over_va", *s.intruder.v0_over_va);
    s.intruder.gap_over_dp = r.number(in, "gap_over_dp", "intruder", "gap_over_dp").value_or(0.05);
    c.non_negative("intruder", "gap_over_dp", s.intruder.gap_over_dp);
    if (auto v = r.number(in, "rest_speed", "intruder", "rest_speed")) { c.positive("intruder", "rest_speed", *v); s.intruder.rest_speed = *v; }
    if (auto v = r.number(in, "rest_time", "intruder", "rest_time")) { c.positive("intruder", "rest_time", *v); s.intruder.rest_time = *v; }
    s.intruder.max_time = r.number(in, "max_time", "intruder", "max_time");
    if (s.intruder.max_time) c.positive("intruder", "max_time", *s.intruder.max_time);
  }

  // bed
  if (auto* bd = r.section("bed")) {
    if (auto src = r.string(bd, "source")) {
      if (*src == "pour") s.bed.source = BedSource::pour;
      else if (*src == "pack") s.bed.source = BedSource::pack;
      else if (*src == "lammps_data") s.bed.source = BedSource::lammps_data;
      else if (*src == "checkpoint") s.bed.source = BedSource::checkpoint;
      else c.fail("bed", "source", "\"" + *src + "\"", "must be \"pour\", \"pack\", \"lammps_data\" or \"checkpoint\"");
    }
    const bool prepared = s.bed.source == BedSource::pour || s.bed.source == BedSource::pack;
    if (auto f = r.string(bd, "file")) {
      std::filesystem::path p(*f);
      if (p.is_relative()) p = std::filesystem::path(s.path).parent_path() / p;
      s.bed.file = p.lexically_normal().string();
    }
    if (!prepared && s.bed.file.empty())
      throw InputError(s.where("bed", "source") + ": source needs [bed] file = \"PATH\"");
    if (!prepared && !std::filesystem::exists(s.bed.file))
      c.fail("bed", "file", "\"" + s.bed.file + "\"", "no such file");
    if (auto l = r.integer(bd, "layers")) {
      if (*l < 1 || *l > 10000) c.fail("bed", "layers", std::to_string(*l), "must be in 1 to 10000");
      s.bed.layers = static_cast<int>(*l);
    }
    if (auto st = r.number(bd, "settle_time", "bed", "settle_time")) { c.non_negative("bed", "settle_time", *st); s.bed.settle_time = *st; }
    if (auto pm = r.number(bd, "pour_mu", "bed", "pour_mu")) { c.non_negative("bed", "pour_mu", *pm); s.bed.pour_mu = *pm; }
    const auto pf = r.number(bd, "packing_fraction", "bed", "packing_fraction");
    const double pf_max = s.dimension == 2 ? 0.9 : 0.7;  // about the densest random packings, and below order
    if (s.bed.source == BedSource::pack) {
      if (!pf) throw InputError(s.where("bed", "source") + ": source = \"pack\" needs [bed] packing_fraction (2D 0.75 to 0.86, 3D 0.55 to 0.635)");
      if (*pf <= 0.1 || *pf >= pf_max)
        c.fail("bed", "packing_fraction", fmt_num(*pf), std::string("must be in (0.1, ") + (s.dimension == 2 ? "0.9" : "0.7") + ")");
      s.bed.packing_fraction = *pf;
    } else if (pf) {
      throw InputError(s.where("bed", "packing_fraction") + ": packing_fraction is for source = \"pack\"");
    }
    if (auto t = r.integer(bd, "intruder_type")) {
      if (s.bed.source != BedSource::lammps_data) c.fail("bed", "intruder_type", std::to_string(*t), "is for [bed] source = \"lammps_data\"");
      if (*t < 1 || *t > 1000000) c.fail("bed", "intruder_type", std::to_string(*t), "must be an atom type, 1 or more");
      s.bed.intruder_type = static_cast<int>(*t);
      for (const char* key : {"diameter", "diameter_over_dp", "density", "v0", "v0_over_va", "gap_over_dp", "position", "velocity"})
        if (s.lines.count(std::string("intruder.") + key))
          throw InputError(s.where("intruder", key) + ": the intruder is the data file's atom of type " + std::to_string(*t) +
                           " ([bed] intruder_type), taken as it is (diameter, mass, position, velocity); remove " + key);
      take_intruder_from_data_file(s);
    }
  }

  // output
  if (auto* o = r.section("output")) {
    if (auto v = r.integer(o, "interval")) { if (*v < 1) c.fail("output", "interval", std::to_string(*v), "must be >= 1"); s.output.interval = *v; }
    s.output.intruder_csv = r.boolean(o, "intruder_csv").value_or(true);
    s.output.energy_csv = r.boolean(o, "energy_csv").value_or(true);
    if (auto v = r.integer(o, "hdf5_interval")) { if (*v < 0) c.fail("output", "hdf5_interval", std::to_string(*v), "must be >= 0"); s.output.hdf5_interval = *v; }
    if (auto v = r.integer(o, "vtu_interval")) { if (*v < 0) c.fail("output", "vtu_interval", std::to_string(*v), "must be >= 0"); s.output.vtu_interval = *v; }
    if (auto v = r.integer(o, "checkpoint_interval")) { if (*v < 0) c.fail("output", "checkpoint_interval", std::to_string(*v), "must be >= 0"); s.output.checkpoint_interval = *v; }
  }

  if (auto* gd = r.section("guards")) {
    if (auto v = r.number(gd, "max_overlap", "guards", "max_overlap")) {
      c.in_range("guards", "max_overlap", *v, 0.0, 1.0, true, "(0, 1]");
      s.guards.max_overlap = *v;
    }
  }
}

}  // namespace

std::string Scene::where(const std::string& section, const std::string& key) const {
  auto it = lines.find(section + "." + key);
  std::string out = path;
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive, GCC bug 105329)
  // on "literal" + std::string&& here.
  if (it != lines.end()) {
    out += ':';
    out += std::to_string(it->second);
  }
  if (!key.empty()) out.append(": [").append(section).append("] ").append(key);
  return out;
}

Scene parse_scene(const std::string& text, const std::string& path) {
  Scene s;
  s.path = path;
  s.source_text = text;
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& err) {
    throw InputError(path + ":" + std::to_string(err.source().begin.line) + ":" +
                     std::to_string(err.source().begin.column) + ": TOML syntax error: " +
                     std::string(err.description()));
  }
  Reader r(root, s);
  r.check_keys();
  read_scene(r, s);

  // [[video]] blocks
  if (const auto* arr = root["video"].as_array()) {
    for (const auto& node : *arr) {
      const auto& t = *node.as_table();
      VideoSpec v;
      auto line = [&](const char* key) {
        const auto* n = t.get(key);
        return path + ":" + std::to_string(n ? n->source().begin.line : t.source().begin.line) + ": [[video]] " + key;
      };
      auto str = [&](const char* key) -> std::optional<std::string> {
        if (const auto* n = t.get(key)) return n->as_string()->get();
        return std::nullopt;
      };
      auto integer = [&](const char* key) -> std::optional<std::int64_t> {
        if (const auto* n = t.get(key)) return n->as_integer()->get();
        return std::nullopt;
      };
      auto number = [&](const char* key) -> std::optional<double> {
        if (const auto* n = t.get(key))
          return n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
        return std::nullopt;
      };
      auto view = str("view");
      if (!view) throw InputError(path + ":" + std::to_string(t.source().begin.line) + ": [[video]] needs view = \"force-chains\" (or displacement, velocity, quantity, photoelastic)");
      static const char* kViews[] = {"force-chains", "displacement", "velocity", "quantity", "photoelastic"};
      std::vector<std::string_view> views(std::begin(kViews), std::end(kViews));
      if (std::find(views.begin(), views.end(), *view) == views.end()) {
        auto c = closest(*view, views);
        throw InputError(line("view") + " = \"" + *view + "\": unknown view; allowed: force-chains, displacement, velocity, quantity, photoelastic" +
                         (c.empty() ? "" : " (did you mean \"" + c + "\"?)"));
      }
      v.view = *view;
      v.file = str("file").value_or(v.view + ".mp4");
      // A name, not a path: every video of a run goes under RUN_DIR/videos/ (so a sweep's
      // runs write their own), and two tables writing one file would overwrite each other.
      if (v.file.find('/') != std::string::npos || v.file.size() <= 4 || v.file.compare(v.file.size() - 4, 4, ".mp4") != 0)
        throw InputError(line("file") + " = \"" + v.file + "\": must be a file name ending in .mp4 (written under RUN_DIR/videos/)");
      for (const VideoSpec& other : s.videos)
        if (other.file == v.file)
          throw InputError(line("file") + " = \"" + v.file + "\": another [[video]] already writes this file; give each its own file = \"NAME.mp4\"");
      if (auto i = integer("interval")) { if (*i < 1) throw InputError(line("interval") + " = " + std::to_string(*i) + ": must be >= 1"); v.interval = *i; }
      if (auto i = integer("fps")) { if (*i < 1 || *i > 240) throw InputError(line("fps") + " = " + std::to_string(*i) + ": must be in 1 to 240"); v.fps = static_cast<int>(*i); }
      if (auto i = integer("width")) { if (*i < 16 || *i > 7680 || *i % 2) throw InputError(line("width") + " = " + std::to_string(*i) + ": must be even, 16 to 7680 (H.264 yuv420p needs even sizes)"); v.width = static_cast<int>(*i); }
      if (auto i = integer("height")) { if (*i < 16 || *i > 4320 || *i % 2) throw InputError(line("height") + " = " + std::to_string(*i) + ": must be even, 16 to 4320 (H.264 yuv420p needs even sizes)"); v.height = static_cast<int>(*i); }
      if (auto m = number("magnify")) { if (!(*m > 0)) throw InputError(line("magnify") + " = " + fmt_num(*m) + ": must be > 0"); v.magnify = *m; }
      if (auto q = str("quantity")) {
        if (*q != "speed" && *q != "dissipated" && *q != "pressure") throw InputError(line("quantity") + " = \"" + *q + "\": must be speed, dissipated or pressure");
        v.quantity = *q;
      }
      if (auto th = number("threshold")) { if (!(*th >= 0)) throw InputError(line("threshold") + " = " + fmt_num(*th) + ": must be >= 0"); v.threshold = *th; }
      if (auto pr = str("preset")) {
        if (!is_x264_preset(*pr)) throw InputError(line("preset") + " = \"" + *pr + "\": must be one of " + kX264Presets);
        v.preset = *pr;
      }
      if (auto cam = str("camera")) {
        if (*cam != "bed" && *cam != "follow") throw InputError(line("camera") + " = \"" + *cam + "\": must be \"bed\" or \"follow\"");
        v.camera = *cam;
      }
      s.videos.push_back(v);
    }
  }
  return s;
}

bool is_x264_preset(const std::string& name) {
  const std::string_view list = kX264Presets;  // "a, b, c": the names between ", "
  for (std::size_t start = 0; start <= list.size();) {
    std::size_t end = list.find(", ", start);
    if (end == std::string_view::npos) end = list.size();
    if (list.substr(start, end - start) == name) return true;
    start = end + 2;
  }
  return false;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the scene file (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

}  // namespace crater
