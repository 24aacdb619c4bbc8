#include "driving_render.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <string>

#include "driving_env.hpp"

namespace rl::driving {

namespace {

constexpr int kWidth = 1400, kHeight = 700;
constexpr double kPi = std::numbers::pi;

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void label(cairo_t* cr, double x, double y, const char* text, double size = 13.0) {
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text);
}

// Top view: the lane between radius -/+ max_lateral_error, the centre line,
// and the path (rho cos theta, rho sin theta), counter-clockwise from (radius, 0).
void draw_road(cairo_t* cr, const std::vector<Sample>& tr, const DrivingConfig& c, double x0,
               double y0, double size) {
  const double r = c.radius, w = c.max_lateral_error;
  const double scale = 0.5 * size * 0.92 / (r + w);
  const double cx = x0 + 0.5 * size, cy = y0 + 0.5 * size;
  const auto to_px = [&](double x, double y, double& px, double& py) {
    px = cx + scale * x;
    py = cy - scale * y;
  };
  // Asphalt.
  cairo_set_source_rgb(cr, 0.78, 0.78, 0.78);
  cairo_arc(cr, cx, cy, scale * (r + w), 0, 2 * kPi);
  cairo_arc_negative(cr, cx, cy, scale * (r - w), 2 * kPi, 0);
  cairo_fill(cr);
  // Lane edges and dashed centre line.
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.5);
  for (double edge : {r - w, r + w}) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, cx, cy, scale * edge, 0, 2 * kPi);
  }
  cairo_stroke(cr);
  const double dash[] = {6.0, 6.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_arc(cr, cx, cy, scale * r, 0, 2 * kPi);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  // Path.
  cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
  cairo_set_line_width(cr, 2.0);
  for (size_t i = 0; i < tr.size(); ++i) {
    double px, py;
    const double rho = r + tr[i].d_rho;
    to_px(rho * std::cos(tr[i].theta), rho * std::sin(tr[i].theta), px, py);
    if (i == 0)
      cairo_move_to(cr, px, py);
    else
      cairo_line_to(cr, px, py);
  }
  cairo_stroke(cr);
  if (!tr.empty()) {
    double px, py;
    const auto& first = tr.front();
    to_px((r + first.d_rho) * std::cos(first.theta), (r + first.d_rho) * std::sin(first.theta), px,
          py);
    cairo_set_source_rgb(cr, 0.1, 0.6, 0.1);
    cairo_arc(cr, px, py, 5, 0, 2 * kPi);
    cairo_fill(cr);
    const auto& last = tr.back();
    to_px((r + last.d_rho) * std::cos(last.theta), (r + last.d_rho) * std::sin(last.theta), px, py);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.7);
    cairo_arc(cr, px, py, 5, 0, 2 * kPi);
    cairo_fill(cr);
  }
  char text[160];
  std::snprintf(text, sizeof text, "road radius %.0f m, lane +/- %.1f m; start (green), end (blue)",
                r, w);
  label(cr, x0 + 10, y0 + size - 8, text);
}

struct Series {
  const char* name;
  double r, g, b;
  std::function<double(const Sample&)> value;
  bool from_first_step = false;  // actions exist from the first step on, not at t = 0
};

// One time plot with its y range, optional limit lines at +/- `limit`.
void draw_plot(cairo_t* cr, const std::vector<Sample>& tr, double x0, double y0, double w, double h,
               const char* title, double y_min, double y_max, double limit,
               const std::vector<Series>& series) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_stroke(cr);
  const double t_end = tr.empty() ? 1.0 : std::max(tr.back().t, 1e-9);
  const auto px = [&](double t) { return x0 + w * t / t_end; };
  const auto py = [&](double y) {
    return y0 + h * (1.0 - (std::clamp(y, y_min, y_max) - y_min) / (y_max - y_min));
  };
  // Zero line and limits.
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_move_to(cr, x0, py(0));
  cairo_line_to(cr, x0 + w, py(0));
  cairo_stroke(cr);
  if (limit > 0) {
    const double dash[] = {4.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.8, 0.2, 0.2);
    for (double y : {-limit, limit}) {
      cairo_move_to(cr, x0, py(y));
      cairo_line_to(cr, x0 + w, py(y));
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  double legend_x = x0 + 8;
  for (const auto& s : series) {
    cairo_set_source_rgb(cr, s.r, s.g, s.b);
    cairo_set_line_width(cr, 1.5);
    const size_t first = s.from_first_step ? 1 : 0;
    for (size_t i = first; i < tr.size(); ++i) {
      if (i == first)
        cairo_move_to(cr, px(tr[i].t), py(s.value(tr[i])));
      else
        cairo_line_to(cr, px(tr[i].t), py(s.value(tr[i])));
    }
    cairo_stroke(cr);
    cairo_rectangle(cr, legend_x, y0 + 8, 14, 4);
    cairo_fill(cr);
    label(cr, legend_x + 18, y0 + 15, s.name, 12);
    legend_x += 40 + 7.5 * static_cast<double>(std::string(s.name).size());
  }
  char text[160];
  std::snprintf(text, sizeof text, "%s   [%.3g, %.3g], t = 0 .. %.2f s", title, y_min, y_max,
                t_end);
  label(cr, x0, y0 - 5, text, 12);
}

}  // namespace

std::string draw_episode_png(const std::vector<Sample>& tr, const DrivingConfig& c) {
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight),
                  &cairo_surface_destroy);
  Context context(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 0.95, 0.95, 0.93);
  cairo_paint(cr);

  draw_road(cr, tr, c, 0, 0, kHeight);

  const double x0 = kHeight + 40, w = kWidth - x0 - 20, h = 135, gap = 35;
  double y = 30;
  const double lat = c.max_lateral_error, head = c.max_heading_error * 180.0 / kPi;
  draw_plot(cr, tr, x0, y, w, h, "lateral error rho - radius (m), lane edges dashed", -1.1 * lat,
            1.1 * lat, lat,
            {{"rho - radius", 0.85, 0.1, 0.1, [](const Sample& s) { return s.d_rho; }}});
  y += h + gap;
  draw_plot(cr, tr, x0, y, w, h, "heading error psi (deg)", -1.1 * head, 1.1 * head, head,
            {{"psi", 0.1, 0.4, 0.8, [](const Sample& s) { return s.psi * 180.0 / kPi; }}});
  y += h + gap;
  const double spd = c.max_speed_error;
  draw_plot(cr, tr, x0, y, w, h, "speed error u - u_exp (m/s)", -1.1 * spd, 1.1 * spd, spd,
            {{"u - u_exp", 0.2, 0.6, 0.2, [](const Sample& s) { return s.d_u; }}});
  y += h + gap;
  draw_plot(
      cr, tr, x0, y, w, h, "actions (normalised)", -1.05, 1.05, 1.0,
      {{"steer delta/max_steer", 0.6, 0.2, 0.6, [](const Sample& s) { return s.steer; }, true},
       {"accel a_x/max_accel", 0.9, 0.5, 0.1, [](const Sample& s) { return s.accel; }, true}});

  std::string png;
  if (cairo_surface_write_to_png_stream(surface.get(), &append_bytes, &png) != CAIRO_STATUS_SUCCESS)
    throw sdk::Error(RL_STATUS_INTERNAL, "driving: cairo could not encode the PNG");
  return png;
}

std::string DrivingEnv::render_png() const { return draw_episode_png(trajectory_, config_); }

}  // namespace rl::driving
