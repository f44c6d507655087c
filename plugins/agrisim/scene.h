// A static scene of leaf discs, vertical cylinders (stems, rods, trunks, poles) and boxes
// (floor, walls, glass), ray-cast with Intel Embree (Debian's libembree-dev): its BVH and
// oriented-disc / round-curve primitives are what a LiDAR simulator needs, far faster per
// ray than anything we would write by hand.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace agrimap::agrisim {

using Vec3 = Eigen::Vector3f;

// Classes of scene objects; also the per-point labels of the simulated clouds.
enum class Cls : std::uint8_t {
  kNone = 0,
  kGround,
  kWall,
  kRod,
  kStem,  // plant stem or maize stalk
  kLeaf,
  kTrunk,
  kPole,
  kGrass,  // inter-row grass
  kShrub,  // vegetation that is not the crop
};

struct Hit {
  float t;  // [m] along the unit ray direction
  Cls cls;
  std::uint32_t id;  // object id: plant id for plant parts, else a running number
  Vec3 normal;       // unit, geometric, facing the ray origin
};

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  void add_disc(const Vec3& centre, const Vec3& normal, float radius, Cls cls, std::uint32_t id);
  // Vertical cylinder of `radius` [m] from z0 to z1 at (x, y) [m].
  void add_cylinder(float x, float y, float radius, float z0, float z1, Cls cls, std::uint32_t id);
  void add_box(const Vec3& lo, const Vec3& hi, Cls cls, std::uint32_t id);
  // A triangle mesh (terrain): `triangles` index `vertices`, three per triangle.
  void add_mesh(const std::vector<Vec3>& vertices, const std::vector<unsigned>& triangles, Cls cls,
                std::uint32_t id);
  // Builds the acceleration structure; call once after adding, before casting.
  void commit();
  // Removes every primitive (keeps the Embree device), to refill and commit again.
  void clear();

  // Nearest hit of the ray o + t d for t in (t_min, t_max); `d` must be unit length.
  std::optional<Hit> cast(const Vec3& o, const Vec3& d, float t_min, float t_max) const;

  std::size_t disc_count() const;
  std::size_t cylinder_count() const;
  std::size_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Nearest hit over several scenes, e.g. static terrain and stalks plus the leaves that move
// from frame to frame (rebuilt per frame without rebuilding the rest).
std::optional<Hit> cast_nearest(const std::vector<const Scene*>& scenes, const Vec3& o,
                                const Vec3& d, float t_min, float t_max);

}  // namespace agrimap::agrisim
