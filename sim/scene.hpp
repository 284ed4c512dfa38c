#pragma once
// A validated scene: what a scene file asks for, in SI units, before anything is derived.
// Parsing and validation live in scene_parser.cpp; the key table (names, units, defaults,
// ranges) in scene_schema.cpp, which docs/scenes.md documents key by key.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace crater {

// A bad scene file, data file or command-line value. The message is one line naming the
// file, line and key and what is allowed. The command exits with status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ContactLaw { hooke, hertz };
enum class MassModel { sphere, disc };  // 2D only: LAMMPS sphere-in-plane or set density/disc
enum class BedSource { pour, pack, lammps_data, checkpoint };

struct GrainsSpec {
  std::int64_t count = 0;
  std::vector<double> diameters;      // m
  std::vector<double> fractions;      // number fractions, sum 1
  std::optional<double> density;      // kg/m^3 (sphere) or kg/m^2 (disc)
  std::optional<double> mass_smallest;  // kg; fixes the density instead
  std::optional<double> mass_per_area_smallest;  // kg/m^2, the study's m_g = m/(pi R_p^2); fixes the density instead
  MassModel mass_model = MassModel::sphere;
  std::uint64_t seed = 1;
};

struct BoxSpec {
  double width = 0;    // x extent, m
  double depth = 0;    // y extent (3D), m
  double height = 0;   // vertical extent, m
  bool periodic_x = true;
  bool periodic_y = true;  // 3D only
};

struct ContactSpec {
  ContactLaw law = ContactLaw::hooke;
  double k_n = 0;       // hooke: N/m; hertz: Pa (N/m^2)
  double k_t = 0;       // same units as k_n
  double gamma_n = 0;   // hooke: 1/s; hertz: 1/(s m)
  double gamma_t = 0;   // same units as gamma_n
  double mu = 0;
  std::optional<double> restitution;  // e for the smallest pair; sets gamma_n
  bool gamma_n_given = false;
  bool clip_normal_force = false;     // LAMMPS default: no clipping
  bool full_step_dashpot = false;     // dashpot = "full_step"; LAMMPS: half step
};

struct TimeSpec {
  std::optional<double> dt;           // s
  double dt_over_tcol = 1.0 / 50.0;
  std::optional<std::int64_t> steps;
  std::optional<double> duration;     // s
  std::optional<double> reference_speed;  // m/s, Hertz t_col (default: V0 or free fall)
  bool allow_unstable = false;
};

// An impact stops at this time after the launch when [intruder] max_time is not given (s).
inline constexpr double kDefaultMaxTime = 2.0;

struct IntruderSpec {
  bool present = false;
  std::optional<double> diameter;     // m
  double diameter_over_dp = 10.0;
  std::optional<double> density;      // same convention as grains
  std::optional<double> v0;           // m/s, downward
  std::optional<double> v0_over_va;
  double gap_over_dp = 0.05;          // gap above the highest grain under it, in D_p
  double rest_speed = 0.0;            // m/s; 0 = 0.02 V0
  double rest_time = 0.0;             // s; 0 = 50 t_col
  std::optional<double> max_time;     // s after the launch; unset = kDefaultMaxTime
  double time_limit() const { return max_time ? *max_time : kDefaultMaxTime; }  // s after the launch
  std::optional<std::array<double, 3>> position;  // m, centre at launch (z = 0 in 2D); unset: over the middle, gap_over_dp above the bed
  std::optional<std::array<double, 3>> velocity;  // m/s at launch; unset: V0 straight down (v0 is then |velocity|)
  // The intruder taken as it is from the LAMMPS data file ([bed] intruder_type): the scene's
  // diameter, v0, position and velocity above are its atom's, and these the rest of it.
  struct FromDataFile {
    std::int64_t id = 0;
    long line = 0;                    // of its Atoms row
    double mass = 0;                  // kg, from the file's density column as LAMMPS reads it
    std::array<double, 3> omega{};    // rad/s
  };
  std::optional<FromDataFile> from_data_file;
};

struct BedSpec {
  BedSource source = BedSource::pour;
  std::string file;                   // LAMMPS data file or checkpoint (resolved path)
  int layers = 10;
  double settle_time = 0;             // s; 0 = automatic
  std::optional<double> pour_mu;      // Coulomb friction while pouring and settling; unset = [contact] mu
  double packing_fraction = 0;        // pack: the bed's target, below 0.9 of its height
  std::optional<int> intruder_type;   // LAMMPS data file: atoms of this type are the intruder; unset = none
};

struct OutputSpec {
  std::int64_t interval = 100;        // steps, for intruder.csv and energy.csv
  bool intruder_csv = true;
  bool energy_csv = true;
  std::int64_t hdf5_interval = 0;     // steps, 0 = no run.h5
  std::int64_t vtu_interval = 0;      // steps, 0 = no vtu/
  std::int64_t checkpoint_interval = 0;  // steps between run checkpoints (crater run --resume), 0 = only at a stop by a signal
};

// The x264 presets a video may be encoded with, fastest (largest file) first, as the
// message of an error lists them; and whether `name` is one.
inline constexpr const char* kX264Presets = "ultrafast, superfast, veryfast, faster, fast, medium";
bool is_x264_preset(const std::string& name);
// The one a video is encoded with unless the scene or `crater render --preset` names another.
inline constexpr const char* kDefaultX264Preset = "veryfast";

struct VideoSpec {
  std::string view;                   // force-chains, displacement, velocity, quantity, photoelastic
  std::string file;                   // under DIR/videos/
  std::int64_t interval = 100;        // steps per frame
  int fps = 30;
  int width = 1920, height = 1080;
  double magnify = 40.0;
  std::string quantity = "speed";
  double threshold = 0.0;             // f/<f> below which contacts are not drawn
  std::string camera = "bed";         // bed or follow
  std::string preset = kDefaultX264Preset;  // x264 preset (kX264Presets): speed of encoding against file size
};

struct GuardSpec {
  double max_overlap = 0.5;           // fraction of the smaller diameter
};

struct Scene {
  std::string path;                   // the file it came from
  std::string name;
  int dimension = 2;
  GrainsSpec grains;
  BoxSpec box;
  ContactSpec contact;
  double gravity = 9.8;               // m/s^2
  TimeSpec time;
  IntruderSpec intruder;
  BedSpec bed;
  OutputSpec output;
  std::vector<VideoSpec> videos;
  GuardSpec guards;
  std::string source_text;            // the file as read, for scene.toml in the run directory
  std::map<std::string, int> lines;   // "section.key" -> line in the file, for messages

  // "FILE:LINE: [section] key" for a message about that key (LINE omitted if unknown).
  std::string where(const std::string& section, const std::string& key) const;
};

// Parses and validates a scene file; throws InputError with a one-line message.
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& path);

}  // namespace crater
