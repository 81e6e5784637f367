#pragma once
// The scenario as read from YAML (interface.md). Plain data, SI units, no behaviour beyond
// sampling distributions. Every field remembers nothing about YAML except `SourceRef`s where a
// later stage (model building, machine loading) may still need to blame a line.
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace stemsim {

/// Where a value came from, for error messages raised after parsing.
struct SourceRef {
  std::string file;
  int line = 0;     // 1-based; 0 = unknown
  std::string key;  // dotted path, e.g. "materials.wheat.contact.steel.loading.table"
};

/// A stem property that is either a constant or a distribution sampled per stem.
struct Distribution {
  enum class Kind { Constant, Normal, Lognormal, Uniform, Empirical };
  Kind kind = Kind::Constant;
  double value = 0.0;           // Constant
  double mean = 0.0, sd = 0.0;  // Normal; Lognormal: mean/sd of the variable itself (not of log)
  double min = 0.0, max = 0.0;  // Uniform; also optional truncation bounds for Normal/Lognormal
  bool truncated = false;       // Normal/Lognormal: resample outside [min, max]
  std::vector<double> values;   // Empirical: values drawn with equal probability (or weights)
  std::vector<double> weights;  // Empirical: optional, same length as values
  SourceRef source;

  static Distribution constant(double v) {
    Distribution d;
    d.value = v;
    return d;
  }
  /// Draws one value. Constant draws consume no random numbers.
  double sample(std::mt19937_64& rng) const;
  /// The mean value (used for time-step estimates and derived defaults).
  double nominal() const;
  /// Smallest and largest value the distribution can produce (for validation).
  double lowest() const;
  double highest() const;
};

// ---------------------------------------------------------------- contact laws
/// Parametric virgin curve (physics.md §2), all per contact: N/m and m.
struct CurveSpec {
  double k_e = 0.0;      // elastic slope, N/m^2 (force per length per deformation)
  double f_y = 0.0;      // yield force per length, N/m
  double k_p = 0.0;      // post-yield (plateau) slope, N/m^2
  double d_touch = 0.0;  // wall-contact deformation, m (0 = derive (D - 2t)/2)
  double k_d = 0.0;      // densification slope beyond d_touch, N/m^2
};

/// The virgin loading curve in exactly one of its forms.
struct LoadingSpec {
  enum class Form { None, Table, PlateTest, Curve, Derived };
  Form form = Form::None;
  // Table: per contact, deformation (m) and force per length (N/m).
  std::vector<double> deformation, force_per_length;
  // PlateTest: as measured, gap reduction (m), plate force (N), sample length (m).
  std::vector<double> gap_reduction, force;
  double sample_length = 0.0;
  CurveSpec curve;
  SourceRef source;
};

struct PlasticitySpec {
  double elastic_limit = 0.0;    // m, d_y: no residual deformation below it
  double lambda_p = 0.0;         // d_p = lambda_p (d_max - d_y), in [0, 1)
  std::vector<double> table_d_max, table_d_p;  // optional measured (d_max, d_p) table, m
  double unload_exponent = 1.0;  // n_u > 0
  SourceRef source;
};

struct DampingSpec {
  enum class Kind { None, Restitution, Ratio };
  Kind kind = Kind::None;
  double value = 0.0;  // restitution coefficient in (0, 1], or damping ratio >= 0
};

/// Intact or damaged parameter set of the plastic law.
struct PlasticSetSpec {
  LoadingSpec loading;
  PlasticitySpec plasticity;
};

/// A plastic-law parameter given as a distribution (e.g. from `stemsim fit --distributions`):
/// every stem draws its own value (the spec holds the distribution's mean).
struct SampledContactParameter {
  enum class Field { K_e, F_y, K_p, D_touch, K_d, ElasticLimit, LambdaP, UnloadExponent, CrackDeformation };
  Field field = Field::K_e;
  bool damaged_set = false;  // the damaged set's own loading/plasticity value
  Distribution distribution;
};

struct ContactSpec {
  std::string model;           // "linear" | "hertz" | "plastic"
  double k = 0.0;              // linear: N/m ; hertz: N/m^1.5
  PlasticSetSpec intact;       // plastic law
  bool has_damage = false;
  double crack_deformation = 0.0;  // m
  double bending_factor = 1.0;     // multiplies joint bending stiffness once damaged
  std::optional<PlasticSetSpec> damaged;  // own curve set; absent = the intact set
  DampingSpec damping;
  std::vector<SampledContactParameter> sampled;  // drawn per stem (README "Contact laws")
  bool damaged_own_loading = false;     // the damaged set gave its own loading block
  bool damaged_own_plasticity = false;  // ... its own plasticity block
  SourceRef source;
};

struct FrictionSpec {
  enum class Model { Spring, WernerHaff };
  Model model = Model::Spring;  // Cundall–Strack spring with Coulomb cap (static friction)
  double mu = 0.0;       // Coulomb coefficient
  double gamma_t = 0.0;  // Werner–Haff viscous coefficient, N s/m (0 = automatic)
  double stiffness_ratio = 2.0 / 7.0;  // spring: k_t / k_n (tangent normal stiffness)
  SourceRef source;      // the entry, for pair-symmetry messages
};

struct MaterialSpec {
  std::string name;
  double wall_density = 0.0;    // kg/m^3 of the wall material
  double youngs_modulus = 0.0;  // Pa
  double shear_modulus = 0.0;   // Pa (0 = E / (2 (1 + 0.3)))
  double yield_stress = 0.0;    // Pa, for the ring-theory default curve (0 = none)
  double hoop_modulus = 0.0;    // Pa, E in the hoop direction for ring theory (0 = E)
  double joint_damping_ratio = 0.0;   // of each joint spring-damper (critical = 1)
  double critical_moment = 0.0;       // N m, joint buckling (0 = never)
  double buckled_bending_factor = 0.05;  // residual bending stiffness after buckling
  std::map<std::string, ContactSpec> contact;   // partner material -> law
  std::map<std::string, FrictionSpec> friction; // partner material -> friction
  SourceRef source;
};

// ---------------------------------------------------------------- stems
struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
};

struct PlacementSpec {
  enum class Type { Line, Fill };
  Type type = Type::Line;
  // Line: first stem starts at `start` along `direction`; further stems of the group are
  // offset by `spacing` (m) along `offset_direction`.
  Vec3 start = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();
  double spacing = 0.0;
  Vec3 offset_direction = Vec3::UnitY();
  // Fill: stems placed without overlap in the box, random, aligned with `direction` or planar
  // (random in the plane whose normal is `direction`).
  Box region;
  bool random_orientation = true;
  bool planar_orientation = false;  // random directions perpendicular to `direction` (lying
                                    // flat in a plane: a pour's layers)
  SourceRef source;
};

struct SupportSpec {
  double at = 0.0;  // fraction of the stem length, 0 = start, 1 = end
  // clamped: position and rotation fixed; pinned: position fixed; sliding: pinned across the
  // stem but free to slide along the stem axis (a roller, e.g. for buckling tests).
  enum class Type { Clamped, Pinned, Sliding };
  Type type = Type::Clamped;
};

struct PointLoadSpec {
  double at = 1.0;  // fraction of the stem length
  Vec3 force = Vec3::Zero();  // N, world frame, constant
};

struct StemGroupSpec {
  std::string material;
  int count = 1;
  int segments = 10;
  Distribution length;          // m
  Distribution outer_diameter;  // m
  Distribution wall_thickness;  // m
  Distribution curvature = Distribution::constant(0.0);  // 1/m, natural, in the plane of
                                                          // `curvature_direction`
  Vec3 curvature_direction = Vec3::UnitZ();
  Distribution taper = Distribution::constant(1.0);  // end diameter / start diameter
  bool damaged = false;          // starts damaged (e.g. after threshing)
  PlacementSpec placement;
  std::vector<SupportSpec> supports;
  std::vector<PointLoadSpec> loads;
  Vec3 initial_velocity = Vec3::Zero();          // m/s
  Vec3 initial_angular_velocity = Vec3::Zero();  // rad/s, rigid-body spin of the whole stem
  SourceRef source;
};

// ---------------------------------------------------------------- machines
struct MotionProfileSpec {
  // Ramp .. Hold prescribe the joint's motion (MotionProfile); Force and Spring make it
  // follow a load (LoadDrivenLaw, README "Load-driven joints").
  enum class Type { Ramp, Cycles, Table, Crank, Hold, Force, Spring };
  Type type = Type::Ramp;
  bool load_driven() const { return type == Type::Force || type == Type::Spring; }
  double velocity = 0.0;            // ramp, cycles: m/s or rad/s along the joint axis
  std::vector<double> amplitudes;   // cycles: peak displacements (magnitude), each then back to 0
  double start_time = 0.0;          // s, before which the joint holds its start position
  std::string table_file;           // table: CSV of time, position (resolved absolute path)
  std::vector<double> table_time, table_position;  // filled when the CSV is read
  double radius = 0.0, rod = 0.0, rpm = 0.0;        // crank: m, m, rev/min
  double phase = 0.0;               // crank: initial crank angle, rad
  // Load-driven joints, force along +axis (N; N m for a revolute joint):
  double force = 0.0;               // force: constant (a cylinder at set pressure)
  double k = 0.0;                   // spring: N/m or N m/rad, >= 0
  double damping = 0.0;             // spring: N s/m or N m s/rad, >= 0
  double preload = 0.0;             // spring: force at q = 0; joint force = preload - k q - damping qdot
  SourceRef source;
};

struct MotionSpec {
  std::string joint;
  MotionProfileSpec profile;
  SourceRef source;
};

// ---------------------------------------------------------------- run settings
struct SimulationSpec {
  double duration = 0.0;        // s (required)
  bool auto_time_step = true;
  /// `time_step: adaptive`: every step's length follows the stiffness in use (sim/adaptive_step).
  /// A scenario file that leaves `time_step` out gets it (read_simulation); a SimulationSpec
  /// built in code keeps `auto` unless it sets this.
  bool adaptive_time_step = false;
  double time_step = 0.0;       // s when not auto
  double safety_factor = 0.3;   // of the stable limit, for auto and adaptive
  double mass_scaling = 1.0;    // density factor
  Vec3 gravity = Vec3::Zero();  // m/s^2
  double global_damping = 0.0;  // 1/s
  std::uint64_t seed = 1;
  static constexpr int kMaxHistoryStations = 48;
  int history_stations = 0;     // plastic history nodes per segment; 0 = automatic
                                // (spacing at most a quarter of the radius, >= 4)
  bool duration_given = true;   // false: left out with `phases` (duration = their total)
  double motion_duration = 0.0; // s, the longest the machine motions can run (phases that
                                // hold them do not count); 0 = duration
  double motion_end() const { return motion_duration > 0.0 ? motion_duration : duration; }
  // Quasi-static bound: kinetic / elastic energy while a machine moves (0 = not checked; a
  // `bulk:` block checks 0.1 unless given). Exceeding it warns in the log and summary.json.
  double max_kinetic_to_elastic = 0.0;
};

/// One entry of `phases:` (README "Phases"). A phase ends after `duration` (s), or, with
/// `until`, when kinetic energy < until_kinetic_to_elastic x elastic energy (after at least
/// min_time) or at max_time (a warning). Machine motions run (their clock counts only the
/// time of running phases) or hold where they are.
struct PhaseSpec {
  std::string name;
  double duration = 0.0;                  // s (phases without `until`)
  bool has_until = false;
  double until_kinetic_to_elastic = 0.0;  // energy criterion of an `until` phase
  double max_time = 0.0;                  // s, limit of an `until` phase
  double min_time = 0.0;                  // s, the criterion is not checked before
  bool motions_run = true;                // `motions: run|hold`; default hold with `until`
  double global_damping = 0.0;            // 1/s, added to simulation.global_damping
  SourceRef source;
};

/// `bulk:` (interface.md "Bulk, baler and restart"): where bulk density and pressure are
/// measured. Density = mass of the stems ahead of the link / (area (height_at_zero - travel)),
/// pressure = force of the stems on the link along its joint axis / area.
struct BulkSpec {
  std::string link;             // the pressing link (plate, plunger)
  double area = 0.0;            // m^2, chamber cross-section under the link
  double height_at_zero = 0.0;  // m, chamber length ahead of the link at joint position 0
  SourceRef source;
};

/// `feed:` (interface.md "Bulk, baler and restart", README "Square baler"): a charge of new
/// stems with a group's properties, placed without overlap in `placement.region`, every time
/// the crank of `joint` passes the dead centre at which its link is retracted from the chamber.
struct FeedSpec {
  std::string joint;          // a joint driven by a `crank` profile
  int group = 0;              // index of the stem group whose properties the charges take
  int count = 0;              // stems per charge
  PlacementSpec placement;    // Fill: region and orientation (default planar, lying flat in z)
  Vec3 velocity = Vec3::Zero();  // m/s, of the stems as they arrive
  SourceRef source;
};

/// A point on a stem whose position and displacement the summary reports
/// (`probes.<name>.dx` etc.), e.g. a cantilever tip.
struct ProbeSpec {
  std::string name;
  int stem = 0;      // stem index in creation order
  double at = 1.0;   // fraction of the stem length
  SourceRef source;
};

struct OutputSpec {
  double every = 0.0;  // s between records (0 = 100 records over the run)
  bool vtk = true;
  bool plots = true;
  std::vector<ProbeSpec> probes;
  double checkpoint_every = 0.0;  // s of simulated time between checkpoints (0 = none)
};

/// One `expect:` entry (interface.md "Regression, sweeps, reports"): a summary metric against a
/// value with a tolerance, a metric within [min, max], or a golden curve (a sensors.csv column
/// against a reference CSV, errors relative to the reference's peak |y|).
struct ExpectSpec {
  enum class Kind { Value, Range, Curve };
  Kind kind = Kind::Value;
  std::string metric;  // Value, Range: dotted summary key, e.g. "peak_force.top_plate"
  double value = 0.0;  // Value
  double rel_tol = 0.0;
  double abs_tol = 0.0;
  std::optional<double> min, max;  // Range: at least one given
  std::string curve, x;            // Curve: sensors.csv columns (y and x)
  std::string reference;           // Curve: absolute path of the reference CSV (may not exist yet)
  double rms_tol = 0.0;            // Curve: RMS error / reference peak |y|
  double max_tol = 0.0;            // Curve: largest error / reference peak |y|
  SourceRef source;
};

struct Scenario {
  std::string name;
  std::string file;           // absolute path of the scenario file
  std::string machine_file;   // absolute path of the URDF ("" = no machine)
  std::map<std::string, std::string> packages;       // package:// name -> folder
  std::map<std::string, std::string> link_materials; // link -> material (default "steel")
  std::vector<MotionSpec> motion;
  std::map<std::string, MaterialSpec> materials;
  std::vector<StemGroupSpec> stems;
  SimulationSpec simulation;
  OutputSpec output;
  std::vector<ExpectSpec> expect;
  std::vector<PhaseSpec> phases;  // empty: one phase of simulation.duration, motions run
  std::optional<BulkSpec> bulk;
  std::optional<FeedSpec> feed;
  /// Hash of the resolved content (the YAML after --set overrides, params files, URDF, motion
  /// tables; not output.checkpoint_every): a checkpoint resumes only the scenario it came from.
  std::string content_hash;
  /// Line of every key read (dotted path -> 1-based line), for messages raised after parsing.
  std::map<std::string, int> key_lines;
  int line_of(const std::string& key) const {
    const auto it = key_lines.find(key);
    return it == key_lines.end() ? 0 : it->second;
  }
};

}  // namespace stemsim
