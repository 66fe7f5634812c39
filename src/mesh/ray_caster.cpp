#include "hskel/mesh/ray_caster.h"

#include <embree3/rtcore.h>

#include <limits>
#include <string>

#include "hskel/core/error.h"

namespace hskel {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw SolverFailure("Embree: cannot create a device (" + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  impl_->scene = rtcNewScene(impl_->device);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), mesh.num_vertices()));
  auto* f = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned), mesh.num_faces()));
  if (!v || !f) {
    rtcReleaseGeometry(geom);
    throw SolverFailure("Embree: cannot allocate the mesh's buffers");
  }
  for (int i = 0; i < mesh.num_vertices(); ++i)
    for (int c = 0; c < 3; ++c) v[3 * i + c] = static_cast<float>(mesh.V()(i, c));
  for (int i = 0; i < mesh.num_faces(); ++i)
    for (int c = 0; c < 3; ++c) f[3 * i + c] = static_cast<unsigned>(mesh.F()(i, c));
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcCommitScene(impl_->scene);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) throw SolverFailure("Embree: cannot build the scene");
}

RayCaster::~RayCaster() = default;

bool RayCaster::segment_free(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double margin) const {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (!(length > 2.0 * margin)) return true;
  const Eigen::Vector3d u = d / length;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = static_cast<float>(from.x()), ray.org_y = static_cast<float>(from.y());
  ray.org_z = static_cast<float>(from.z());
  ray.dir_x = static_cast<float>(u.x()), ray.dir_y = static_cast<float>(u.y()), ray.dir_z = static_cast<float>(u.z());
  ray.tnear = static_cast<float>(margin);
  ray.tfar = static_cast<float>(length - margin);
  ray.time = 0.0f;
  ray.mask = std::numeric_limits<unsigned>::max();
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar >= 0.0f;  // Embree sets tfar to -inf on a hit
}

}  // namespace hskel
