// png.cpp — rlhost._core.decode_png: a PNG (as the render extensions write
// it) as an RGB uint8 array of shape (height, width, 3), decoded by cairo.
#include <cairo.h>

#include <cstring>
#include <string>

#include "core.hpp"

namespace rl::python {

namespace {

struct Reader {
  const std::string* data;
  size_t at = 0;
};

cairo_status_t read(void* closure, unsigned char* out, unsigned int length) {
  auto* r = static_cast<Reader*>(closure);
  if (r->at + length > r->data->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(out, r->data->data() + r->at, length);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}

py::array_t<uint8_t> decode_png(const py::bytes& png) {
  const std::string data = png;
  Reader reader{&data};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(&read, &reader);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(s));
    cairo_surface_destroy(s);
    throw py::value_error("not a PNG picture: " + why);
  }
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const cairo_format_t format = cairo_image_surface_get_format(s);
  const unsigned char* p = cairo_image_surface_get_data(s);
  py::array_t<uint8_t> rgb({h, w, 3});
  uint8_t* o = rgb.mutable_data();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint32_t px;
      std::memcpy(&px, p + y * stride + 4 * x, 4);
      uint32_t a = format == CAIRO_FORMAT_ARGB32 ? (px >> 24) : 255u;
      auto channel = [&](int shift) -> uint8_t {
        const uint32_t c = (px >> shift) & 0xffu;  // premultiplied by alpha
        return a == 0 ? 0 : static_cast<uint8_t>(std::min<uint32_t>(255u, (c * 255u + a / 2) / a));
      };
      uint8_t* q = o + (static_cast<size_t>(y) * w + x) * 3;
      q[0] = channel(16);
      q[1] = channel(8);
      q[2] = channel(0);
    }
  cairo_surface_destroy(s);
  return rgb;
}

}  // namespace

void bind_png(py::module_& m) { m.def("decode_png", &decode_png, py::arg("png")); }

}  // namespace rl::python
