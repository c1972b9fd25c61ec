// foon::sim::Scene: a table-top scene for one recipe, as data.
//
// A Scene is what data/scenes/*.yaml describe (the loader is
// foon/scene/scene_loader.hpp): a table whose top is divided into a grid of
// cells, the robot's mount, the objects on the cells (or stacked on one
// another) and how to randomize the layout. BulletWorld (foon/sim/bullet_world.hpp)
// builds the physical world from it.
//
// Frames and units (metres, radians, kilograms throughout):
// * world: z up, gravity along -z; the floor is the plane z = 0.
// * table: origin at the centre of the table's TOP surface, z up, x across the
//   table's depth (away from the robot's edge), y along its width.
//   T_world_table = translation (x, y, height) * rotation yaw about z.
// * cell: origin at the centre of the cell on the table top, z up, x along the
//   cell's longer side (for square cells: the table's x). A long cell lying
//   along the table's y is rotated +pi/2 about z from the table frame.
// * object: origin at the centre of the object's outer shape (box centre, the
//   middle of a cylinder's axis). A box's sides are along x, y, z; a cylinder's
//   axis is the object's z (axis: z) or x (axis: x, e.g. a cucumber lying down).
//   "upright" is the pose the object is described in: object z up. "tipped" is
//   the object turned a quarter turn onto its side: a cylinder about its y axis
//   (a glass lying on its side, a cucumber standing on its end), a box about
//   its x axis.
// * yaw: an object on a cell is yawed about the vertical from the cell frame
//   (so a knife follows its long cell); an object stacked on another is yawed
//   from the table frame.
//
// Cell layout: rows run from the table's -x edge (the robot's side) towards +x,
// starting `margin` in from the edge, with `gap` between rows. Row r, cell c is
// named "cell_<r>_<c>" (0-based; row 0 is nearest the robot, c counts towards
// +y). A row's cells are laid along y, `gap` apart, the row centred on the
// table's width, each cell centred in the row's depth. Cell footprints come
// from the size of their category: [length, breadth]; a small or wide cell is
// length x breadth in table x, y; a long cell lies along the row's depth when
// the row is at least its length deep, otherwise along the row (table y).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "foon/planning/size_class.hpp"
#include "foon/scene/object_role.hpp"
#include "foon/scene/scene_error.hpp"

namespace foon::sim {

/// The size class of objects and cells (foon/planning/size_class.hpp; its
/// to_string names it): an object goes only into a cell of its category.
using SizeCategory = foon::SizeClass;
/// The inverse of to_string(SizeCategory); std::nullopt for any other text.
inline std::optional<SizeCategory> size_category_from_string(const std::string& text) {
  return size_class_from_string(text);
}

/// The outer collision shape of an object, in the object frame.
struct Shape {
  enum class Kind { Box, Cylinder };
  enum class Axis { Z, X };  ///< a cylinder's axis in the object frame

  Kind kind = Kind::Box;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  ///< box: full extents along x, y, z
  double radius_m = 0.0;                                 ///< cylinder
  double length_m = 0.0;                                 ///< cylinder: extent along its axis
  Axis axis = Axis::Z;                                   ///< cylinder

  /// Full extents of the shape's bounding box along object x, y, z.
  Eigen::Vector3d extents_m() const;
};

/// An open-topped (or narrow-necked) hollow object: walls of `wall_thickness_m`
/// around the sides, a bottom plate of `bottom_thickness_m`. When the opening is
/// smaller than the inside, a top plate of wall thickness with the opening in
/// its middle closes the rest (a bottle's neck, a shaker's lid). Only axis-z
/// cylinders and boxes can be containers.
struct ContainerSpec {
  double wall_thickness_m = 0.0;
  double bottom_thickness_m = 0.0;
  /// Size of the opening in the top: cylinder: diameter (x = y); box: x, y.
  /// Equal to the inner size for an open top.
  Eigen::Vector2d opening_m = Eigen::Vector2d::Zero();
};

/// How an object initially stands: as described, or a quarter turn onto its side.
enum class Posture { Upright, Tipped };

/// One object of the scene.
struct SceneObject {
  std::string name;                      ///< instance name, a PDDL name: "bottle_vodka"
  std::string type;                      ///< FOON object type: "bottle", "drinking glass"
  std::optional<std::string> foon_name;  ///< FOON object this instance stands for, when not `type`
  SizeCategory category = SizeCategory::Small;
  Shape shape;
  double mass_kg = 0.0;
  double friction = 0.5;  ///< Coulomb coefficient against a friction-1 surface (the table)
  std::optional<ContainerSpec> container;
  std::vector<std::string> contents;  ///< FOON ingredient names ("vodka"); containers only
  /// Exactly one of cell / on_object is set: the cell it stands on, or the
  /// object it is stacked on (centred on it).
  std::string cell;
  std::string on_object;
  double yaw_rad = 0.0;  ///< about the vertical, from the cell frame (or table frame when stacked)
  Posture posture = Posture::Upright;
  /// What the object is for (a made scene writes the catalogue's role); none:
  /// its micro roles follow from its type name (assign_roles_from_type).
  std::optional<ObjectRole> role;
  std::size_t source_line =
      0;  ///< 1-based line in the scene file; 0 when built in code (same below)

  bool is_container() const { return container.has_value(); }
};

/// Inside of a container in its object frame: full extents x, y (cylinder:
/// diameter) and z, and the z of its inner bottom and of its top (object
/// frame). Throws foon::InputError when `object` is not a container.
struct InnerVolume {
  Eigen::Vector3d size_m;
  double bottom_z_m;
  double top_z_m;
  bool cylindrical;
  /// Is a point (object frame, m) within the inner footprint, no lower than
  /// `below_bottom_m` under the inner bottom and no higher than the top?
  bool contains(const Eigen::Vector3d& p_object, double below_bottom_m = 0.0) const;
};
InnerVolume inner_volume(const SceneObject& object);

/// One cell of the table's grid.
struct Cell {
  std::string name;  ///< "cell_<row>_<col>"
  int row = 0;
  int col = 0;
  SizeCategory category = SizeCategory::Small;
  Eigen::Vector2d centre_table_m = Eigen::Vector2d::Zero();  ///< x, y in the table frame
  Eigen::Vector2d size_m = Eigen::Vector2d::Zero();          ///< extents along table x, y
  /// True when the cell frame's x is the table's y (a long cell along a row).
  bool rotated = false;
};

/// The grid as written: rows of cell categories.
struct GridSpec {
  double margin_m = 0.0;
  double gap_m = 0.0;
  /// [length, breadth] of each category's cells.
  std::map<SizeCategory, Eigen::Vector2d> cell_size_m;
  struct Row {
    double depth_m = 0.0;
    std::vector<SizeCategory> cells;
    std::size_t source_line = 0;
  };
  std::vector<Row> rows;
  std::size_t source_line = 0;
};

struct Table {
  Eigen::Vector2d size_m = Eigen::Vector2d::Zero();  ///< top extents along table x, y
  double height_m = 0.0;                             ///< top surface above the floor
  double thickness_m = 0.0;  ///< of the top slab (the physical table is that slab)
  double x_m = 0.0;          ///< table centre in the world
  double y_m = 0.0;
  double yaw_rad = 0.0;
  GridSpec grid;
  std::size_t source_line = 0;
};

/// Where the robot is mounted. T_world_base = translation (x, y, z) * yaw about z.
struct RobotMount {
  std::string urdf;  ///< path relative to the data root (see resolve_data_path), e.g.
                     ///< robots/iiwa7/iiwa7.urdf
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double yaw_rad = 0.0;
  /// Horizontal distance from the base axis to the farthest cell centre the
  /// arm reaches with the tool pointing down near the table top (objects are
  /// grasped over their cell's centre); every cell centre must lie within it.
  /// When the randomization moves the base (moves_the_base()), only the
  /// centres of cells objects stand on: a free cell out of reach is left out
  /// of the symbolic world (foon/scene/symbolic_scene.hpp), so no plan puts
  /// anything there.
  double reach_m = 0.0;
  /// Horizontal distance from the base axis to the nearest cell centre the arm
  /// reaches that way (an arm's elbow limit keeps its wrist off the shoulder:
  /// about 0.40 m for the iiwa 7 R800 with our gripper); 0 = no inner limit.
  /// Checked as reach_m is.
  double min_reach_m = 0.0;
  std::size_t source_line = 0;
};

/// How randomized() changes the scene (all draws from the seed).
struct Randomization {
  /// Permute the objects on cells among all cells of their category (objects
  /// stacked on them move along).
  bool shuffle = false;
  /// Added to each object's yaw: uniform in [min, max]; for an object on a
  /// cell, the first of six draws with which it still fits its cell, else none.
  double yaw_min_rad = 0.0;
  double yaw_max_rad = 0.0;
  /// Each is tipped with tip_probability if it is on a cell, carries nothing
  /// and fits its cell lying down (with its yaw, 0 or pi/2).
  std::vector<std::string> tip_objects;
  double tip_probability = 0.0;
  /// Objects (small boxes) the last two draws may move. With stack_probability
  /// the first obstacle, if on a cell, is stacked on a uniformly drawn stack
  /// target that is upright, on a cell and carries nothing. With
  /// between_probability the next obstacle (the first if none was stacked) is
  /// moved to the free cell of its category that lies most nearly on the
  /// straight line from the robot base to a uniformly drawn object on a cell
  /// (not an obstacle), nearer the robot than that object and within half a
  /// cell + 5 cm of the line; if no object has such a cell nothing moves.
  std::vector<std::string> obstacles;
  std::vector<std::string> stack_targets;  ///< objects an obstacle may be stacked on
  double stack_probability = 0.0;
  double between_probability = 0.0;

  // Layout variations: each off unless set (add_layout_variations() sets them
  // all, foon_exec --layout-variations). They draw from a generator stream of
  // their own, so a scene without them randomizes exactly as it did before.
  /// With this probability the table is mirrored left-right about its centre
  /// line (the table's x axis, the robot's forward axis when it faces the
  /// table's middle): each row's cells reversed, each object moved to the
  /// mirrored cell with its yaw mirrored, the robot base mirrored too.
  double mirror_probability = 0.0;
  /// The robot base moved by x, y each uniform in [-max, max] (world frame,
  /// m; >= 0) and turned by a uniform yaw in [min, max] (rad, within
  /// [-pi, pi]). A drawn offset with which some object could not stand on a
  /// cell within reach (see randomized()) is drawn again, up to
  /// kBaseOffsetDraws times; then the last draw is halved until it fits (at
  /// worst no offset; the yaw is kept, it does not change the reach).
  Eigen::Vector2d base_offset_max_m = Eigen::Vector2d::Zero();
  double base_yaw_min_rad = 0.0;
  double base_yaw_max_rad = 0.0;
  /// Boxes added to free cells within reach: a uniform count in [min, max]
  /// (fewer when fewer free cells of their category are within reach), named
  /// extra_obstacle_<k> (k from 1, the first names not taken), type "box",
  /// listed among `obstacles` in the result (clutter the robot may move,
  /// never food, in no recipe).
  struct ExtraObstacles {
    int count_min = 0;
    int count_max = 0;
    SizeCategory category = SizeCategory::Small;
    Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< box extents x, y, z
    double mass_kg = 0.0;
    double friction = 0.5;  ///< as SceneObject::friction
    std::size_t source_line = 0;
  };
  ExtraObstacles extra_obstacles;
  std::size_t source_line = 0;
};

/// Draws of a base offset before it is shrunk (randomized(); count, >= 1).
inline constexpr int kBaseOffsetDraws = 8;
/// Free cells of its category within reach an extra obstacle leaves (count):
/// a box goes on a free cell only while more than this many are free, so
/// the robot keeps a cell to set things down on and to move clutter to (a
/// grid with none left makes every micro problem that sets something down
/// unsolvable).
inline constexpr std::size_t kExtraObstacleFreeCellsKept = 1;
/// Most extra obstacles a scene may ask for (count; bounds what files ask).
inline constexpr int kMaxExtraObstacles = 10;
/// Largest base offset a scene may ask for along x or y (m).
inline constexpr double kMaxBaseOffsetM = 1.0;

// The defaults of add_layout_variations() (foon_exec --layout-variations).
/// Base offset range along world x and y: +-this (m).
inline constexpr double kLayoutBaseOffsetM = 0.10;
/// Base yaw range: +-this (rad; 10 degrees).
inline constexpr double kLayoutBaseYawRad = 0.17453292519943295;
/// Probability of mirroring the table.
inline constexpr double kLayoutMirrorProbability = 0.5;
/// Extra obstacles: count range [min, max], small boxes as obstacle_box_1 of
/// the bundled scenes (m, kg, Coulomb coefficient).
inline constexpr int kLayoutExtraObstaclesMin = 1;
inline constexpr int kLayoutExtraObstaclesMax = 2;
inline constexpr double kLayoutExtraObstacleSizeXM = 0.07;
inline constexpr double kLayoutExtraObstacleSizeYM = 0.07;
inline constexpr double kLayoutExtraObstacleSizeZM = 0.05;
inline constexpr double kLayoutExtraObstacleMassKg = 0.12;
inline constexpr double kLayoutExtraObstacleFriction = 0.6;

/// Turns on every layout variation the randomization does not set yet, with
/// the defaults above (base +-0.10 m and +-10 degrees, mirror p = 0.5, one or
/// two small boxes); variations it sets keep their values.
void add_layout_variations(Randomization& randomization);

struct Scene {
  std::string name;
  std::string source_file;  ///< the file it was loaded from ("" when built in code)
  Table table;
  /// compute_cells(table): the loader fills it; code that builds or changes
  /// a scene's grid calls compute_cells (validate_scene checks they agree).
  std::vector<Cell> cells;
  RobotMount robot;
  std::vector<SceneObject> objects;
  Randomization randomization;

  const SceneObject* find_object(const std::string& name) const;
  SceneObject* find_object(const std::string& name);
  const Cell* find_cell(const std::string& name) const;
};

/// The cells of a grid on a table, in row-major order. Does not validate (the
/// loader and validate_scene() do).
std::vector<Cell> compute_cells(const Table& table);

Eigen::Isometry3d T_world_table(const Table& table);
Eigen::Isometry3d T_world_robot_base(const RobotMount& robot);
/// The frame of a cell (on the table top). Throws foon::InputError for an unknown cell.
Eigen::Isometry3d T_world_cell(const Scene& scene, const std::string& cell_name);

/// Rotation from the object frame to the frame it is described in when placed
/// with the given posture and yaw: Rz(yaw) * (tipped ? quarter turn : identity).
Eigen::Matrix3d placement_rotation(const SceneObject& object);
/// Half of the object's vertical extent in its placement (upright or tipped),
/// i.e. the height of its origin above the surface it stands on.
double resting_half_height_m(const SceneObject& object);
/// The object's initial pose: on its cell (bottom `clearance_m` above the
/// table top) or centred on top of the object it is stacked on. Throws
/// foon::InputError for unknown names or a stacking cycle. Linear, no recursion.
Eigen::Isometry3d initial_T_world_object(const Scene& scene, const std::string& object_name,
                                         double clearance_m = 0.0005);

/// Every problem of a scene built in code or loaded (unknown or duplicate
/// names, category mismatches, cycles, objects not fitting their cell, cells off
/// the table or out of the robot's reach, bad dimensions, ...), one each, with
/// the source line of the part it is about (0 when built in code).
std::vector<SceneProblem> scene_problems(const Scene& scene);
/// Throws SceneError (a foon::ParseError naming Scene::source_file, or
/// "<scene NAME>" for a scene built in code) listing all of scene_problems()
/// when there are any.
void validate_scene(const Scene& scene);

/// Whether the cell's centre lies within the robot's reach and outside its
/// min_reach (horizontally, from the base axis).
bool within_reach(const Scene& scene, const Cell& cell);

/// Whether the randomization moves the robot base (a base_offset). A scene
/// whose randomization does may have free cells out of reach (scene_problems
/// then checks the reach of the cells objects stand on only); any other
/// scene must reach every cell.
bool moves_the_base(const Randomization& randomization);

/// A copy of the scene randomized as its `randomization` block says,
/// deterministically for a seed (the same on every platform: the generator and
/// the draws are libfoon's own, not the standard library's). The result is
/// valid (validate_scene passes). Order: mirror, base (offset and yaw), then
/// shuffle, yaw, tip, stack, between, extra obstacles; objects are only ever
/// moved to cells within reach of the (moved) base.
Scene randomized(const Scene& scene, std::uint64_t seed);

/// A path from the scene file (robot.urdf) as an existing file: `relative`
/// under the first of the scene file's directory and its ancestors where it
/// exists (data/scenes/x.yaml -> the repository or share/foon root). An
/// absolute path is returned as is if it exists. Throws foon::IoError naming
/// the places looked in when the file is nowhere.
/// Where a robot named by package alone (`robot: iiwa7`) stands: on a
/// pedestal flush with the table top (z = table height), facing the table's
/// +x, centred on the table's y, behind its -x edge so that the centre line of
/// row 0's cells lies kDefaultMountClearanceM beyond min_reach_m from the base
/// axis; reach_m and min_reach_m as given (metres, from the robot description).
RobotMount default_robot_mount(const Table& table, const std::vector<Cell>& cells, double reach_m,
                               double min_reach_m);
/// How far beyond the robot's inner reach row 0's centre line lies (m).
inline constexpr double kDefaultMountClearanceM = 0.01;

std::string resolve_data_path(const Scene& scene, const std::string& relative);

}  // namespace foon::sim
