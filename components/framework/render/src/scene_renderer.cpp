#include "ethoarena/render/scene_renderer.hpp"

#include <GL/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ethoarena::render {
namespace {

using Eigen::Vector3d;

constexpr Rgb kFloorLight{0.80F, 0.76F, 0.66F};
constexpr Rgb kFloorDark{0.72F, 0.68F, 0.58F};
constexpr Rgb kWallColour{0.86F, 0.86F, 0.84F};
constexpr Rgb kDoorColour{0.45F, 0.28F, 0.13F};
constexpr Rgb kDoorwayColour{0.10F, 0.09F, 0.08F};
constexpr Rgb kChairColour{0.55F, 0.38F, 0.20F};
constexpr Rgb kNoseColour{0.12F, 0.10F, 0.10F};
constexpr Rgb kBackground{0.13F, 0.13F, 0.15F};

// Brightness of a face from its unit normal: a fixed light per axis direction, blended by the
// squared normal components (they sum to 1). Up is exactly 1 so top faces keep their base colour.
float shade(const Vector3d& n) {
  const double x2 = n.x() * n.x();
  const double y2 = n.y() * n.y();
  const double z2 = n.z() * n.z();
  const double s = x2 * (n.x() > 0 ? 0.80 : 0.70) + y2 * (n.y() > 0 ? 0.62 : 0.88) +
                   z2 * (n.z() > 0 ? 1.00 : 0.40);
  return static_cast<float>(s);
}

class MeshBuilder {
 public:
  explicit MeshBuilder(Mesh& mesh) : mesh_(mesh) {}

  // A planar quad a-b-c-d; winding is fixed so that its front face looks along `outward`.
  void quad(Vector3d a, Vector3d b, Vector3d c, Vector3d d, const Vector3d& outward, Rgb colour) {
    Vector3d n = (b - a).cross(c - a);
    if (n.dot(outward) < 0) {
      std::swap(b, d);
      n = -n;
    }
    n.normalize();
    const float s = shade(n);
    const Rgb shaded{colour.r * s, colour.g * s, colour.b * s};
    triangle(a, b, c, shaded);
    triangle(a, c, d, shaded);
  }

  // A box centred at `centre` (z = its vertical centre), half-sizes `half`, turned by `yaw` about
  // z.
  void box(const Vector3d& centre, const Vector3d& half, double yaw, Rgb colour,
           bool bottom = false) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
    boxr(centre, half, r, colour, bottom);
  }

  // A box with a full rotation.
  void boxr(const Vector3d& centre, const Vector3d& half, const Eigen::Matrix3d& r, Rgb colour,
            bool bottom = false) {
    const auto corner = [&](double sx, double sy, double sz) {
      return Vector3d(centre + r * Vector3d(sx * half.x(), sy * half.y(), sz * half.z()));
    };
    const Vector3d ex = r.col(0);
    const Vector3d ey = r.col(1);
    const Vector3d ez = r.col(2);
    quad(corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1), ez, colour);
    if (bottom) {
      quad(corner(-1, -1, -1), corner(1, -1, -1), corner(1, 1, -1), corner(-1, 1, -1), -ez, colour);
    }
    quad(corner(1, -1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(1, -1, 1), ex, colour);
    quad(corner(-1, -1, -1), corner(-1, 1, -1), corner(-1, 1, 1), corner(-1, -1, 1), -ex, colour);
    quad(corner(-1, 1, -1), corner(1, 1, -1), corner(1, 1, 1), corner(-1, 1, 1), ey, colour);
    quad(corner(-1, -1, -1), corner(1, -1, -1), corner(1, -1, 1), corner(-1, -1, 1), -ey, colour);
  }

  // An upright prism with `sides` faces (a low-poly cylinder), base at z0, with a top cap.
  void prism(double x, double y, double z0, double radius, double height, int sides, double yaw,
             Rgb colour) {
    const Vector3d top_centre(x, y, z0 + height);
    for (int i = 0; i < sides; ++i) {
      const double a0 = yaw + 2.0 * std::numbers::pi * i / sides;
      const double a1 = yaw + 2.0 * std::numbers::pi * (i + 1) / sides;
      const Vector3d p0(x + radius * std::cos(a0), y + radius * std::sin(a0), z0);
      const Vector3d p1(x + radius * std::cos(a1), y + radius * std::sin(a1), z0);
      const Vector3d up(0, 0, height);
      const Vector3d mid = (p0 + p1) / 2.0 - Vector3d(x, y, z0);
      quad(p0, p1, p1 + up, p0 + up, mid, colour);
      triangle_facing(top_centre, p0 + up, p1 + up, Vector3d::UnitZ(), colour);
    }
  }

 private:
  void triangle_facing(const Vector3d& a, Vector3d b, Vector3d c, const Vector3d& outward,
                       Rgb colour) {
    Vector3d n = (b - a).cross(c - a);
    if (n.dot(outward) < 0) {
      std::swap(b, c);
      n = -n;
    }
    const float s = shade(n.normalized());
    triangle(a, b, c, {colour.r * s, colour.g * s, colour.b * s});
  }

  void triangle(const Vector3d& a, const Vector3d& b, const Vector3d& c, Rgb colour) {
    for (const Vector3d* p : {&a, &b, &c}) {
      mesh_.positions.insert(
          mesh_.positions.end(),
          {static_cast<float>(p->x()), static_cast<float>(p->y()), static_cast<float>(p->z())});
      mesh_.colours.insert(mesh_.colours.end(), {colour.r, colour.g, colour.b});
    }
  }

  Mesh& mesh_;
};

void add_room(const Scene& s, MeshBuilder& m) {
  // Floor tiles of about 1 m give depth cues at a handful of triangles.
  const int nx = std::max(1, static_cast<int>(std::lround(s.width)));
  const int ny = std::max(1, static_cast<int>(std::lround(s.depth)));
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double x0 = s.width * i / nx;
      const double x1 = s.width * (i + 1) / nx;
      const double y0 = s.depth * j / ny;
      const double y1 = s.depth * (j + 1) / ny;
      m.quad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, Vector3d::UnitZ(),
             (i + j) % 2 == 0 ? kFloorLight : kFloorDark);
    }
  }
  // Walls face into the room; with back-face culling the walls between camera and room vanish.
  const double h = s.wall_height;
  const double w = s.width;
  const double d = s.depth;
  m.quad({0, 0, 0}, {w, 0, 0}, {w, 0, h}, {0, 0, h}, Vector3d::UnitY(), kWallColour);
  m.quad({0, d, 0}, {w, d, 0}, {w, d, h}, {0, d, h}, -Vector3d::UnitY(), kWallColour);
  m.quad({0, 0, 0}, {0, d, 0}, {0, d, h}, {0, 0, h}, Vector3d::UnitX(), kWallColour);
  m.quad({w, 0, 0}, {w, d, 0}, {w, d, h}, {w, 0, h}, -Vector3d::UnitX(), kWallColour);
}

// A wall as a start point, the direction along it and the normal pointing into the room.
struct WallFrame {
  Vector3d start;
  Vector3d along;
  Vector3d inward;
};

WallFrame wall_frame(const Scene& s, Wall wall) {
  switch (wall) {
    case Wall::kSouth:
      return {{0, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY()};
    case Wall::kNorth:
      return {{0, s.depth, 0}, Vector3d::UnitX(), -Vector3d::UnitY()};
    case Wall::kWest:
      return {{0, 0, 0}, Vector3d::UnitY(), Vector3d::UnitX()};
    case Wall::kEast:
      break;
  }
  return {{s.width, 0, 0}, Vector3d::UnitY(), -Vector3d::UnitX()};
}

void add_door(const Scene& s, MeshBuilder& m) {
  const Door& door = s.door;
  const WallFrame f = wall_frame(s, door.wall);
  const Vector3d up = Vector3d::UnitZ() * std::min(door.height, s.wall_height);
  const Vector3d& along = f.along;
  const Vector3d& inward = f.inward;
  const Vector3d hinge = f.start + along * (door.offset - door.width / 2.0) + inward * 0.01;
  const Vector3d far_jamb = hinge + along * door.width;
  const double open = std::clamp(door.open, 0.0, 1.0);
  if (open > 0.0) {
    m.quad(hinge, far_jamb, far_jamb + up, hinge + up, inward, kDoorwayColour);
  }
  // The leaf swings about the hinge into the room.
  const double angle = open * std::numbers::pi / 2.0;
  const Vector3d leaf = (along * std::cos(angle) + inward * std::sin(angle)) * door.width;
  const Vector3d offset = inward * 0.01;
  const Vector3d leaf_normal = (inward * std::cos(angle) - along * std::sin(angle));
  m.quad(hinge + offset, hinge + offset + leaf, hinge + offset + leaf + up, hinge + offset + up,
         leaf_normal, kDoorColour);
}

void add_chair(const Pose2& p, MeshBuilder& m) {
  const Vector3d fwd(std::cos(p.heading), std::sin(p.heading), 0);
  m.box({p.x, p.y, 0.44}, {0.22, 0.22, 0.03}, p.heading, kChairColour);
  const Vector3d back = Vector3d(p.x, p.y, 0.72) - fwd * 0.2;
  m.box(back, {0.02, 0.22, 0.26}, p.heading, kChairColour);
  const Vector3d side(-fwd.y(), fwd.x(), 0);
  for (const double a : {-1.0, 1.0}) {
    for (const double b : {-1.0, 1.0}) {
      const Vector3d leg = Vector3d(p.x, p.y, 0.205) + fwd * (0.18 * a) + side * (0.18 * b);
      m.box(leg, {0.02, 0.02, 0.205}, p.heading, kChairColour);
    }
  }
}

void add_dog(const Dog& dog, MeshBuilder& m) {
  const Rgb body = anxiety_colour(dog.anxiety);
  const Rgb darker{body.r * 0.8F, body.g * 0.8F, body.b * 0.8F};
  const double yaw = dog.pose.heading;
  const Vector3d fwd(std::cos(yaw), std::sin(yaw), 0);
  const Vector3d side(-fwd.y(), fwd.x(), 0);
  const Vector3d centre(dog.pose.x, dog.pose.y, 0);
  constexpr double kBodyHalfHeight = 0.12;
  m.box(centre + Vector3d(0, 0, kDogBodyTop - kBodyHalfHeight),
        {kDogBodyLength / 2.0, kDogBodyWidth / 2.0, kBodyHalfHeight}, yaw, body);
  constexpr double kLegTop = kDogBodyTop - 2 * kBodyHalfHeight;
  for (const double a : {-1.0, 1.0}) {
    for (const double b : {-1.0, 1.0}) {
      const Vector3d leg =
          centre + fwd * (0.26 * a) + side * (0.09 * b) + Vector3d(0, 0, kLegTop / 2);
      m.box(leg, {0.04, 0.04, kLegTop / 2}, yaw, darker);
    }
  }
  // Head on a short neck in front of the body, turned by head_yaw; a dark nose shows where it
  // looks.
  const double head_yaw = yaw + dog.head_yaw;
  const Vector3d head_fwd(std::cos(head_yaw), std::sin(head_yaw), 0);
  const Vector3d neck = centre + fwd * (kDogBodyLength / 2.0);
  const Vector3d head = neck + head_fwd * 0.10 + Vector3d(0, 0, kDogBodyTop + 0.10);
  m.box(head, {0.12, 0.10, 0.10}, head_yaw, body);
  m.box(head + head_fwd * 0.15 + Vector3d(0, 0, -0.03), {0.05, 0.05, 0.04}, head_yaw, kNoseColour);
  // Tail: a thin bar leaving the back of the body upwards, swung sideways by tail_angle.
  const double tail_yaw = yaw + std::numbers::pi + dog.tail_angle;
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(tail_yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.6, Vector3d::UnitY()))
          .toRotationMatrix();
  const Vector3d root = centre - fwd * (kDogBodyLength / 2.0) + Vector3d(0, 0, kDogBodyTop - 0.03);
  m.boxr(root + r * Vector3d(0.15, 0, 0), {0.15, 0.025, 0.025}, r, darker, true);
}

void add_human(const Human& h, MeshBuilder& m) {
  const Rgb light{std::min(1.0F, h.colour.r * 0.6F + 0.4F),
                  std::min(1.0F, h.colour.g * 0.6F + 0.4F),
                  std::min(1.0F, h.colour.b * 0.6F + 0.4F)};
  const double yaw = h.pose.heading;
  const Vector3d fwd(std::cos(yaw), std::sin(yaw), 0);
  const double body_top = h.sitting ? 1.25 : 1.50;
  const double body_base = h.sitting ? 0.47 : 0.0;
  if (h.sitting) {
    // Thighs forward over the seat, shins down to the floor.
    m.box(Vector3d(h.pose.x, h.pose.y, 0.52) + fwd * 0.2, {0.2, 0.17, 0.06}, yaw, h.colour);
    m.box(Vector3d(h.pose.x, h.pose.y, 0.23) + fwd * 0.38, {0.06, 0.15, 0.23}, yaw, h.colour);
  }
  m.prism(h.pose.x, h.pose.y, body_base, 0.22, body_top - body_base, 8, yaw, h.colour);
  m.prism(h.pose.x, h.pose.y, body_top + 0.02, 0.13, 0.24, 6, yaw, light);
  m.box(Vector3d(h.pose.x, h.pose.y, body_top + 0.14) + fwd * 0.14, {0.03, 0.04, 0.03}, yaw,
        kNoseColour);
}

void add_toy(const Toy& toy, MeshBuilder& m) {
  m.box({toy.x, toy.y, std::max(toy.z, 0.07)}, {0.07, 0.07, 0.07}, std::numbers::pi / 4, kToyColour,
        true);
}

}  // namespace

void build_scene_mesh(const Scene& scene, Mesh& mesh) {
  MeshBuilder m(mesh);
  add_room(scene, m);
  add_door(scene, m);
  for (const Pose2& chair : scene.chairs)
    add_chair(chair, m);
  for (const Human& human : scene.humans)
    add_human(human, m);
  if (scene.dog) add_dog(*scene.dog, m);
  if (scene.toy) add_toy(*scene.toy, m);
}

SceneRenderer::SceneRenderer(GlContext& context) : context_(context) {}

const Image& SceneRenderer::render(const Scene& scene) {
  return render(scene, Camera::overview(scene, context_.width(), context_.height()));
}

const Image& SceneRenderer::render(const Scene& scene, const Camera& camera) {
  context_.make_current();
  mesh_.clear();
  build_scene_mesh(scene, mesh_);

  const int w = context_.width();
  const int h = context_.height();
  glViewport(0, 0, w, h);
  glClearColor(kBackground.r, kBackground.g, kBackground.b, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glShadeModel(GL_FLAT);

  const Eigen::Matrix4f projection =
      camera.projection_matrix(static_cast<double>(w) / h).cast<float>();
  const Eigen::Matrix4f view = camera.view_matrix().cast<float>();
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(projection.data());  // Eigen is column-major, as GL expects
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view.data());

  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh_.positions.data());
  glColorPointer(3, GL_FLOAT, 0, mesh_.colours.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh_.positions.size() / 3));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);

  const auto pixels = context_.finish_and_read();
  rgba_bottom_up_to_image(pixels.data(), w, h, image_);
  return image_;
}

}  // namespace ethoarena::render
