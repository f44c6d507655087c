#include "scene.h"

#include <embree3/rtcore.h>

#include <stdexcept>
#include <vector>

namespace agrimap::agrisim {

struct Scene::Impl {
  struct Tag {
    Cls cls;
    std::uint32_t id;
  };
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<float> disc_xyzr, disc_normals, cyl_xyzr, tri_xyz;
  std::vector<unsigned> tri_index;
  std::vector<Tag> disc_tags, cyl_tags, tri_tags;  // per primitive (box: per triangle)
  unsigned disc_geom = RTC_INVALID_GEOMETRY_ID, cyl_geom = RTC_INVALID_GEOMETRY_ID,
           tri_geom = RTC_INVALID_GEOMETRY_ID;

  Impl() {
    // One thread: builds are small, and the simulator parallelises over frames itself.
    device = rtcNewDevice("threads=1");
    if (!device) throw std::runtime_error("Embree device could not be created");
  }
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
  template <class T>
  static void fill(RTCGeometry g, RTCBufferType type, unsigned slot, RTCFormat fmt,
                   const std::vector<T>& data, std::size_t stride_elems) {
    void* buf = rtcSetNewGeometryBuffer(g, type, slot, fmt, stride_elems * sizeof(T),
                                        data.size() / stride_elems);
    std::copy(data.begin(), data.end(), static_cast<T*>(buf));
  }
  unsigned attach(RTCGeometry g) {
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    return id;
  }
};

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

void Scene::add_disc(const Vec3& c, const Vec3& n, float r, Cls cls, std::uint32_t id) {
  const Vec3 u = n.normalized();
  impl_->disc_xyzr.insert(impl_->disc_xyzr.end(), {c.x(), c.y(), c.z(), r});
  impl_->disc_normals.insert(impl_->disc_normals.end(), {u.x(), u.y(), u.z()});
  impl_->disc_tags.push_back({cls, id});
}

void Scene::add_cylinder(float x, float y, float r, float z0, float z1, Cls cls, std::uint32_t id) {
  impl_->cyl_xyzr.insert(impl_->cyl_xyzr.end(), {x, y, z0, r, x, y, z1, r});
  impl_->cyl_tags.push_back({cls, id});
}

void Scene::add_box(const Vec3& lo, const Vec3& hi, Cls cls, std::uint32_t id) {
  const unsigned base = static_cast<unsigned>(impl_->tri_xyz.size() / 3);
  for (int i = 0; i < 8; ++i) {
    impl_->tri_xyz.push_back((i & 1) ? hi.x() : lo.x());
    impl_->tri_xyz.push_back((i & 2) ? hi.y() : lo.y());
    impl_->tri_xyz.push_back((i & 4) ? hi.z() : lo.z());
  }
  // Two triangles per face of the cube with corners indexed by bits (x, y, z).
  static const unsigned faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                       {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    impl_->tri_index.insert(impl_->tri_index.end(), {base + f[0], base + f[1], base + f[2],
                                                     base + f[0], base + f[2], base + f[3]});
    impl_->tri_tags.push_back({cls, id});
    impl_->tri_tags.push_back({cls, id});
  }
}

void Scene::add_mesh(const std::vector<Vec3>& vertices, const std::vector<unsigned>& triangles,
                     Cls cls, std::uint32_t id) {
  const unsigned base = static_cast<unsigned>(impl_->tri_xyz.size() / 3);
  for (const Vec3& v : vertices) impl_->tri_xyz.insert(impl_->tri_xyz.end(), {v.x(), v.y(), v.z()});
  for (unsigned i : triangles) impl_->tri_index.push_back(base + i);
  impl_->tri_tags.insert(impl_->tri_tags.end(), triangles.size() / 3, Impl::Tag{cls, id});
}

void Scene::commit() {
  Impl& m = *impl_;
  if (m.scene) rtcReleaseScene(m.scene);
  m.scene = rtcNewScene(m.device);
  // Watertight: rays through a shared triangle edge (a box face's diagonal) must hit.
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
  if (!m.disc_tags.empty()) {
    RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT);
    Impl::fill(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, m.disc_xyzr, 4);
    Impl::fill(g, RTC_BUFFER_TYPE_NORMAL, 0, RTC_FORMAT_FLOAT3, m.disc_normals, 3);
    m.disc_geom = m.attach(g);
  }
  if (!m.cyl_tags.empty()) {
    RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    Impl::fill(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, m.cyl_xyzr, 4);
    std::vector<unsigned> starts(m.cyl_tags.size());
    for (unsigned i = 0; i < starts.size(); ++i) starts[i] = 2 * i;
    Impl::fill(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, starts, 1);
    m.cyl_geom = m.attach(g);
  }
  if (!m.tri_tags.empty()) {
    RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    Impl::fill(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, m.tri_xyz, 3);
    Impl::fill(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.tri_index, 3);
    m.tri_geom = m.attach(g);
  }
  rtcCommitScene(m.scene);
}

void Scene::clear() {
  Impl& m = *impl_;
  for (auto* v : {&m.disc_xyzr, &m.disc_normals, &m.cyl_xyzr, &m.tri_xyz}) v->clear();
  m.tri_index.clear();
  m.disc_tags.clear(), m.cyl_tags.clear(), m.tri_tags.clear();
  m.disc_geom = m.cyl_geom = m.tri_geom = RTC_INVALID_GEOMETRY_ID;
  commit();
}

std::optional<Hit> Scene::cast(const Vec3& o, const Vec3& d, float t_min, float t_max) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = o.x(), rh.ray.org_y = o.y(), rh.ray.org_z = o.z();
  rh.ray.dir_x = d.x(), rh.ray.dir_y = d.y(), rh.ray.dir_z = d.z();
  rh.ray.tnear = t_min, rh.ray.tfar = t_max;
  rh.ray.time = 0.f, rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  const Impl::Tag* tag = nullptr;
  if (rh.hit.geomID == impl_->disc_geom) tag = &impl_->disc_tags[rh.hit.primID];
  if (rh.hit.geomID == impl_->cyl_geom) tag = &impl_->cyl_tags[rh.hit.primID];
  if (rh.hit.geomID == impl_->tri_geom) tag = &impl_->tri_tags[rh.hit.primID];
  if (!tag) return std::nullopt;
  Vec3 n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  n.normalize();
  if (n.dot(d) > 0) n = -n;
  return Hit{rh.ray.tfar, tag->cls, tag->id, n};
}

std::size_t Scene::disc_count() const { return impl_->disc_tags.size(); }
std::size_t Scene::cylinder_count() const { return impl_->cyl_tags.size(); }
std::size_t Scene::triangle_count() const { return impl_->tri_tags.size(); }

std::optional<Hit> cast_nearest(const std::vector<const Scene*>& scenes, const Vec3& o,
                                const Vec3& d, float t_min, float t_max) {
  std::optional<Hit> best;
  for (const Scene* s : scenes) {
    // Each later scene only needs to beat the nearest hit so far.
    auto h = s->cast(o, d, t_min, best ? best->t : t_max);
    if (h) best = h;
  }
  return best;
}

}  // namespace agrimap::agrisim
