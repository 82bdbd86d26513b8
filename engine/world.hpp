// The running simulation: particles, walls and contacts advanced by velocity Verlet.
//
// A World is created from a WorldDef (validated on creation; DefinitionError names the field) and
// then only stepped: the definition is not kept in sync with the state. One step is
//   1. half kick and drift: v += F/m dt/2, x += v dt (and the same for spin), walls move;
//   2. particles below the deletion height are removed;
//   3. the Verlet lists are rebuilt if anything moved half a skin; at each rebuild the particles
//      are renumbered in the order of their grid cells (a Morton curve), so that neighbours are
//      neighbours in memory too;
//   4. forces: contacts (the contact law), gravity, motion damping;
//   5. second half kick: v += F/m dt/2.
// Contacts see the mid-step velocity, which is also the velocity over the step for the
// incremental shear and rolling springs.
//
// Threads (set_threads): steps 1, 4 and 5 run on a team of threads, each taking a contiguous range
// of particles. Each pair is evaluated once (by the thread of its lower-numbered particle, or, for
// a pair across two threads' ranges, by any member in a first pass) and each
// particle's force and torque is then summed by its own thread in one fixed order: the pairs where
// it is the higher-numbered particle (in list order), then its own pairs, then its walls, exactly
// the order in which one thread adds them. So the trajectory is bit-identical for every number of
// threads, and the same definition always gives the same trajectory.
//
// The contact law is a template parameter (contact_law.hpp): BasicWorld<Law> owns the particles,
// walls, lists, threads and the integration, and asks the law for everything about a contact: its
// reach (for the neighbour search and the cell size), its per-pair coefficients (at each rebuild),
// its force and torques (in the force pass), whether it touches and its elastic energy (for the
// observables), and what it remembers (NeighborList<Law::History>, saved by world_state.cpp).
// The study layer uses World, which holds the BasicWorld of the law its definition chooses
// (law_choice.hpp); the members are defined in world.cpp and world_state.cpp and instantiated
// there for every law of EngineLaws.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "engine/contact_law.hpp"
#include "engine/definitions.hpp"
#include "engine/law_choice.hpp"
#include "engine/laws/linear_rolling_vdw3.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/particles.hpp"
#include "engine/thread_team.hpp"
#include "engine/vector_path.hpp"
#include "engine/wall.hpp"

namespace repose::engine {

struct Observables {
  double kinetic_translational_j = 0;    // sum 1/2 m v^2
  double kinetic_rotational_j = 0;       // sum 1/2 I omega^2
  double gravitational_potential_j = 0;  // sum -m g.x (zero at the origin)
  double elastic_energy_j = 0;  // normal, shear and rolling springs, at the last force pass
  double max_speed_m_s = 0;
  double mean_speed_m_s = 0;
  std::size_t contact_count = 0;  // touching particle-particle and particle-wall contacts
  std::size_t particle_count = 0;

  double kinetic_j() const { return kinetic_translational_j + kinetic_rotational_j; }
};

// One touching contact, for inspection and tests.
struct ContactRecord {
  std::uint32_t particle;  // index of body 2 (the particle, or the higher-index particle)
  std::int64_t other;      // index of the other particle, or -(wall + 1) for a wall
  double overlap_m;
};

template <ContactLaw LawT>
class BasicWorld {
 public:
  using Law = LawT;
  // The space of the law's bodies (space.hpp), and its particles, walls and definitions.
  using Space = typename Law::Space;
  using Vec = typename Space::Vec;
  using Rotation = typename Space::Rotation;
  using Particles = BasicParticles<Space>;
  using Wall = typename WallsOf<Space>::Wall;
  using WorldDef = BasicWorldDef<Space>;
  using ContactForce = BasicContactForce<Space>;
  using List = NeighborList<typename Law::History>;

  explicit BasicWorld(const WorldDef& def);
  ~BasicWorld();
  BasicWorld(BasicWorld&&) noexcept;
  BasicWorld& operator=(BasicWorld&&) noexcept;

  // Threads for the time step (1: the calling thread alone). Changes nothing in the results;
  // may be changed between steps.
  void set_threads(int threads);
  int threads() const { return team_ ? team_->size() : 1; }

  // The code that evaluates the contact law (vector_path.hpp): by default default_vector_path().
  // Changes nothing in the results; may be changed between steps. A law without a batch loop
  // takes the scalar path whatever is asked; vector_path() tells the one in use. Throws
  // DefinitionError for a path the CPU lacks.
  void set_vector_path(VectorPath path);
  VectorPath vector_path() const { return path_; }
  // From this many particles on, a vector path's force pass asks the cache for what it reads next
  // (ContactLanes::prefetch), which changes no result. On this project's machines (1 MiB of L2
  // per core) it made the settling box about 1.5x as fast at 100,000 and 1,000,000 disks, broke
  // even at 50,000-70,000, and cost 3-15 % at 3,000-30,000 (docs/performance.md).
  static constexpr std::size_t kPrefetchFromParticles = 60000;

  void step();
  void run(std::int64_t steps) {
    for (std::int64_t s = 0; s < steps; ++s) step();
  }

  // Time.
  double time_step_s() const { return dt_; }
  double stability_limit_s() const { return stability_limit_; }
  double time_s() const { return time_; }
  std::int64_t step_count() const { return steps_; }

  // Particles (indices change when particles are deleted or renumbered at a neighbour-list
  // rebuild; Particles::id does not).
  const Particles& particles() const { return p_; }
  std::size_t particle_count() const { return p_.size(); }
  MassModel mass_model() const { return mass_model_; }

  // Walls.
  const std::vector<Wall>& walls() const { return walls_; }
  void set_wall_velocity(std::size_t wall, const Vec& velocity_m_s);

  // Removes the particles for which remove(i) is true (their contacts go with them); returns how
  // many were removed. For procedures such as trimming a settled fill to its height.
  std::size_t remove_particles(const std::function<bool(std::size_t)>& remove);
  const std::vector<Vec>& wall_forces() const { return wall_force_; }  // N, on each wall

  Observables observe() const;
  std::vector<ContactRecord> contacts() const;
  std::uint64_t state_hash() const;

  // Checkpoints (world_state.cpp). save_state gives the evolving state bit for bit: particles,
  // walls, both neighbour lists with their contact springs, the rebuild reference and the time.
  // restore_state puts it into a World created from the same definition (same walls, contact
  // model and time step), which then continues the saved trajectory bit-identically, for any
  // thread count. Throws DefinitionError("state", ...) for bytes of another format or world.
  // The bytes are this build's memory layout (doubles as stored), for checkpoint files that the
  // same program reads back, not an exchange format.
  std::string save_state() const;
  void restore_state(std::string_view bytes);
  std::int64_t neighbor_rebuilds() const { return search_.rebuild_count(); }
  const List& neighbor_pairs() const { return pairs_; }          // particle-particle Verlet list
  double interaction_reach_m() const { return law_.reach_m(); }  // range beyond touching
  const Law& contact_law() const { return law_; }

 private:
  // The result of one pair over a step, kept for the threads' ordered sums.
  struct PairOutput {
    ContactForce force;
    bool active = false;  // within range (a force was computed)
  };

  void kick_and_drift(std::size_t begin, std::size_t end, double& max_move_sq, bool& fell);
  void compute_forces(double dt_s, bool kick);
  void cross_pairs(int member, double dt_s);
  void start_range_sums(std::size_t begin, std::size_t end);
  void force_range(std::size_t begin, std::size_t end, double dt_s, bool kick);
  void force_range_in_lanes(std::size_t begin, std::size_t end, double dt_s, bool kick);
  void finish_particle(std::size_t i, Vec contact_force, Rotation torque, double dt_s, bool kick);
  void finish_range_in_lanes(std::size_t begin, std::size_t end, double dt_s, bool kick);
  bool pair_force(std::size_t i, std::uint32_t e, double dt_s, ContactForce& out);
  void wall_forces_of(std::size_t i, double dt_s, Vec& force, Rotation& torque);
  void wall_contacts_in_lanes(std::size_t begin, std::size_t end, double dt_s);
  void sum_wall_forces();
  void rebuild_lists();
  void sort_by_cell();
  void refresh_pair_constants();
  void prepare_thread_buffers();
  void delete_fallen_particles();
  void compact(const std::vector<char>& keep);

  Law law_;
  MassModel mass_model_;
  double thickness_m_;
  Vec gravity_;
  MotionDampingDef damping_;
  std::optional<double> deletion_height_m_;

  Particles p_;
  std::vector<Wall> walls_;
  std::vector<Vec> wall_force_;
  BasicNeighborSearch<Space, Wall> search_;
  List pairs_;
  List wall_pairs_;
  // The law's coefficients per listed pair, refreshed at each rebuild so that the time step
  // computes none of them.
  typename PairTableOf<Law>::type pair_k_;  // aligned with the particle pairs' entries
  typename PairTableOf<Law>::type wall_k_;  // aligned with the wall pairs' entries
  std::vector<std::uint32_t> pair_rows_;    // each particle pair's row (batched laws only)
  std::vector<std::uint32_t> wall_rows_;    // each wall pair's particle (batched laws only)
  std::vector<double> wall_geometry_;       // the walls for the batched wall pass, this step's
  std::vector<ContactForce> wall_out_;      // per wall entry, for the walls' ordered sums
  std::vector<std::uint8_t> wall_active_;
  // Threads: member m takes particles range_begin_[m] .. range_begin_[m+1] (ranges of about equal
  // work: particles and their list entries); cross_ lists the pairs (row, entry) whose partner is
  // in a later range, in entry order, evaluated into pair_out_ first, shared evenly among the
  // members; cross_in_ lists them (partner, entry) by partner, each partner's in entry order.
  std::unique_ptr<ThreadTeam> team_;
  std::vector<std::size_t> range_begin_{0, 0};
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cross_;
  std::vector<PairOutput> pair_out_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cross_in_;
  std::vector<double> member_move_sq_;  // per member, in the drift: max |dx|^2 since the rebuild
  std::vector<char> member_fell_;       // per member, in the drift: a particle fell below

  VectorPath path_ = VectorPath::scalar;
  double dt_ = 0;
  double stability_limit_ = 0;
  double time_ = 0;
  std::int64_t steps_ = 0;
};

// A world of spheres in space (issue 25), stepped directly: the study layer does not use it yet.
using World3 = BasicWorld<LinearRollingVdw3>;

// The world the study layer steps: a BasicWorld of the law its definition chooses
// (ContactModelDef::law, law_choice.hpp), picked once at creation. Each call is forwarded to that
// world; the time step runs entirely inside it, so the law still inlines into the force loop.
class World {
 public:
  // The plane's, as every law it holds has them (BasicWorld's aliases).
  using Space = Plane;
  using WorldDef = engine::WorldDef;
  using Particles = engine::Particles;

 private:
  // One alternative per law of EngineLaws, in ContactLawKind order.
  using Alternatives = std::variant<BasicWorld<LinearRollingVdw>, BasicWorld<HertzMindlin>>;
  static_assert(std::variant_size_v<Alternatives> == std::tuple_size_v<EngineLaws>);
  // law() reads the kind from the alternative's index.
  static_assert(
      std::is_same_v<std::variant_alternative_t<
                         static_cast<std::size_t>(ContactLawKind::hertz_mindlin), Alternatives>,
                     BasicWorld<HertzMindlin>>);

  static Alternatives make(const WorldDef& def) {
    return with_contact_law(def, [&def](const auto& law) -> Alternatives {
      using L = std::decay_t<decltype(law)>;
      return Alternatives(std::in_place_type<BasicWorld<L>>, def);
    });
  }
  template <class F>
  decltype(auto) visit(F&& f) {
    return std::visit(std::forward<F>(f), world_);
  }
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), world_);
  }

 public:
  explicit World(const WorldDef& def) : world_(make(def)) {}

  ContactLawKind law() const { return static_cast<ContactLawKind>(world_.index()); }
  // The world of law L (throws std::bad_variant_access for another law), for tests and tools that
  // need the law's own types (its lists, its history).
  template <class L>
  BasicWorld<L>& of_law() {
    return std::get<BasicWorld<L>>(world_);
  }
  template <class L>
  const BasicWorld<L>& of_law() const {
    return std::get<BasicWorld<L>>(world_);
  }

  void set_threads(int threads) {
    visit([threads](auto& w) { w.set_threads(threads); });
  }
  int threads() const {
    return visit([](const auto& w) { return w.threads(); });
  }
  void set_vector_path(VectorPath path) {
    visit([path](auto& w) { w.set_vector_path(path); });
  }
  VectorPath vector_path() const {
    return visit([](const auto& w) { return w.vector_path(); });
  }
  void step() {
    visit([](auto& w) { w.step(); });
  }
  void run(std::int64_t steps) {
    visit([steps](auto& w) { w.run(steps); });
  }
  double time_step_s() const {
    return visit([](const auto& w) { return w.time_step_s(); });
  }
  double stability_limit_s() const {
    return visit([](const auto& w) { return w.stability_limit_s(); });
  }
  double time_s() const {
    return visit([](const auto& w) { return w.time_s(); });
  }
  std::int64_t step_count() const {
    return visit([](const auto& w) { return w.step_count(); });
  }
  const Particles& particles() const {
    return visit([](const auto& w) -> const Particles& { return w.particles(); });
  }
  std::size_t particle_count() const {
    return visit([](const auto& w) { return w.particle_count(); });
  }
  MassModel mass_model() const {
    return visit([](const auto& w) { return w.mass_model(); });
  }
  const std::vector<Wall>& walls() const {
    return visit([](const auto& w) -> const std::vector<Wall>& { return w.walls(); });
  }
  void set_wall_velocity(std::size_t wall, const Vec& velocity_m_s) {
    visit([&](auto& w) { w.set_wall_velocity(wall, velocity_m_s); });
  }
  std::size_t remove_particles(const std::function<bool(std::size_t)>& remove) {
    return visit([&remove](auto& w) { return w.remove_particles(remove); });
  }
  const std::vector<Vec>& wall_forces() const {
    return visit([](const auto& w) -> const std::vector<Vec>& { return w.wall_forces(); });
  }
  Observables observe() const {
    return visit([](const auto& w) { return w.observe(); });
  }
  std::vector<ContactRecord> contacts() const {
    return visit([](const auto& w) { return w.contacts(); });
  }
  std::uint64_t state_hash() const {
    return visit([](const auto& w) { return w.state_hash(); });
  }
  std::string save_state() const {
    return visit([](const auto& w) { return w.save_state(); });
  }
  void restore_state(std::string_view bytes) {
    visit([bytes](auto& w) { w.restore_state(bytes); });
  }
  std::int64_t neighbor_rebuilds() const {
    return visit([](const auto& w) { return w.neighbor_rebuilds(); });
  }
  double interaction_reach_m() const {
    return visit([](const auto& w) { return w.interaction_reach_m(); });
  }

 private:
  Alternatives world_;
};

}  // namespace repose::engine
