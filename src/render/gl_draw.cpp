#include "render/gl_draw.hpp"

#include <GL/gl.h>

#include <cmath>
#include <stdexcept>

namespace swarmnav::render {

namespace {
constexpr double kPi = 3.14159265358979323846;
void colour(Rgb c) { glColor3ub(c.r, c.g, c.b); }

// a polyline of any width as quads, with a disc at every joint (GL's wide lines stop at the
// driver's limit and leave gaps at corners)
void thick_line(const DrawLine& l) {
  colour(l.colour);
  const double h = l.width / 2;
  glBegin(GL_QUADS);
  for (std::size_t i = 1; i < l.points.size(); ++i) {
    const Point2 a = l.points[i - 1], b = l.points[i];
    const double dx = b[0] - a[0], dy = b[1] - a[1], len = std::hypot(dx, dy);
    if (len <= 0.0) continue;
    const double nx = -dy / len * h, ny = dx / len * h;
    glVertex2d(a[0] + nx, a[1] + ny);
    glVertex2d(b[0] + nx, b[1] + ny);
    glVertex2d(b[0] - nx, b[1] - ny);
    glVertex2d(a[0] - nx, a[1] - ny);
  }
  glEnd();
}

void disc(Point2 c, double r, Rgb rgb) {
  colour(rgb);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(c[0], c[1]);
  const int sides = 32;
  for (int k = 0; k <= sides; ++k) glVertex2d(c[0] + r * std::cos(2 * kPi * k / sides), c[1] + r * std::sin(2 * kPi * k / sides));
  glEnd();
}
}  // namespace

Image draw_shapes(OsmesaContext& context, const DrawList& list) {
  if (context.width() != list.width || context.height() != list.height)
    throw std::runtime_error("render: the draw list's size differs from the context's");
  context.make_current();
  // pixel coordinates, y down, no depth, no blending: flat colours land exactly
  glViewport(0, 0, list.width, list.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, list.width, list.height, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glClearColor(list.background.r / 255.f, list.background.g / 255.f, list.background.b / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBegin(GL_QUADS);
  for (const DrawRect& r : list.rects) {
    colour(r.colour);
    glVertex2d(r.x0, r.y0);
    glVertex2d(r.x1, r.y0);
    glVertex2d(r.x1, r.y1);
    glVertex2d(r.x0, r.y1);
  }
  glEnd();
  for (const DrawLine& l : list.lines) {
    thick_line(l);
    for (const Point2& p : l.points) disc(p, l.width / 2, l.colour);
  }
  for (const DrawDisc& d : list.discs) disc(d.centre, d.radius, d.colour);
  return context.read();
}

}  // namespace swarmnav::render
