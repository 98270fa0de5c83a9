#include "gvins/simulator/world/textures.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gvins::sim::world {

namespace {

// A float canvas with wrap-around drawing (so textures tile).
class Canvas {
 public:
  explicit Canvas(int size, double fill = 0.5) : n_(size), v_(static_cast<size_t>(size) * size, fill) {}
  double& at(int x, int y) {
    x = ((x % n_) + n_) % n_;
    y = ((y % n_) + n_) % n_;
    return v_[static_cast<size_t>(y) * n_ + x];
  }
  int size() const { return n_; }
  void rect(double x0, double y0, double w, double h, double value, double alpha = 1.0) {
    for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y0 + h)); ++y) {
      for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x0 + w)); ++x) {
        double& p = at(x, y);
        p = (1 - alpha) * p + alpha * value;
      }
    }
  }
  void ellipse(double cx, double cy, double rx, double ry, double value, double alpha = 1.0) {
    for (int y = static_cast<int>(cy - ry) - 1; y <= static_cast<int>(cy + ry) + 1; ++y) {
      for (int x = static_cast<int>(cx - rx) - 1; x <= static_cast<int>(cx + rx) + 1; ++x) {
        const double dx = (x - cx) / rx;
        const double dy = (y - cy) / ry;
        if (dx * dx + dy * dy <= 1.0) {
          double& p = at(x, y);
          p = (1 - alpha) * p + alpha * value;
        }
      }
    }
  }
  // Tileable value noise with `cells` lattice cells across, added with amplitude `a` (zero-mean).
  void noise(int cells, double a, RandomStream& rng) {
    std::vector<double> lattice(static_cast<size_t>(cells) * cells);
    for (double& l : lattice) l = rng.uniform() - 0.5;
    auto L = [&](int i, int j) { return lattice[static_cast<size_t>(((j % cells) + cells) % cells) * cells + ((i % cells) + cells) % cells]; };
    for (int y = 0; y < n_; ++y) {
      for (int x = 0; x < n_; ++x) {
        const double fx = static_cast<double>(x) * cells / n_;
        const double fy = static_cast<double>(y) * cells / n_;
        const int ix = static_cast<int>(fx);
        const int iy = static_cast<int>(fy);
        const double sx = (fx - ix) * (fx - ix) * (3 - 2 * (fx - ix));
        const double sy = (fy - iy) * (fy - iy) * (3 - 2 * (fy - iy));
        const double top = L(ix, iy) * (1 - sx) + L(ix + 1, iy) * sx;
        const double bottom = L(ix, iy + 1) * (1 - sx) + L(ix + 1, iy + 1) * sx;
        at(x, y) += 2.0 * a * (top * (1 - sy) + bottom * sy);
      }
    }
  }
  void grain(double a, RandomStream& rng) {
    for (double& p : v_) p += a * (rng.uniform() - 0.5);
  }
  GrayImage image() const {
    GrayImage out;
    out.width = out.height = n_;
    out.pixels.resize(v_.size());
    for (size_t i = 0; i < v_.size(); ++i) {
      out.pixels[i] = static_cast<uint8_t>(std::lround(255.0 * std::clamp(v_[i], 0.0, 1.0)));
    }
    return out;
  }

 private:
  int n_;
  std::vector<double> v_;
};

double uniform(RandomStream& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

}  // namespace

GrayImage groundTexture(int size, RandomStream& rng, double brightness) {
  Canvas c(size, brightness);
  c.noise(4, 0.12, rng);
  c.noise(16, 0.08, rng);
  c.noise(64, 0.05, rng);
  const double scale = size / 512.0;
  for (int i = 0; i < static_cast<int>(700 * scale * scale); ++i) {  // pebbles and leaves: corners everywhere
    const double x = uniform(rng, 0, size), y = uniform(rng, 0, size);
    const double r = uniform(rng, 1.5, 7.0) * scale;
    const double value = rng.uniform() < 0.5 ? uniform(rng, 0.05, 0.3) : uniform(rng, 0.7, 0.95);
    if (rng.uniform() < 0.5) {
      c.ellipse(x, y, r, r * uniform(rng, 0.5, 1.0), value);
    } else {
      c.rect(x, y, 2 * r, r * uniform(rng, 0.6, 1.6), value);
    }
  }
  for (int i = 0; i < static_cast<int>(40 * scale * scale); ++i) {  // larger patches (soil, leaf litter)
    c.ellipse(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 10, 30) * scale,
              uniform(rng, 8, 20) * scale, uniform(rng, 0.2, 0.8), 0.45);
  }
  c.grain(0.08, rng);
  return c.image();
}

GrayImage asphaltTexture(int size, RandomStream& rng) {
  Canvas c(size, 0.28);
  c.noise(8, 0.05, rng);
  c.noise(64, 0.05, rng);
  c.grain(0.12, rng);
  for (int i = 0; i < size; ++i) {
    c.ellipse(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 0.8, 2.5), uniform(rng, 0.8, 2.5),
              uniform(rng, 0.5, 0.8));
  }
  return c.image();
}

GrayImage roadTexture(int size, RandomStream& rng) {
  Canvas c(size, 0.28);
  c.noise(8, 0.05, rng);
  c.noise(64, 0.04, rng);
  c.grain(0.12, rng);
  for (int i = 0; i < size / 2; ++i) {
    c.ellipse(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 0.8, 2.0), uniform(rng, 0.8, 2.0),
              uniform(rng, 0.5, 0.75));
  }
  const double line = size / 60.0;
  c.rect(size * 0.03, 0, line, size, 0.9);          // edge lines along v
  c.rect(size * 0.97 - line, 0, line, size, 0.9);
  c.rect(size * 0.5 - line / 2, 0, line, size * 0.4, 0.9);  // dashed centre line
  for (int i = 0; i < 12; ++i) {  // patches and repairs
    c.rect(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 10, 40), uniform(rng, 10, 60),
           uniform(rng, 0.18, 0.4), 0.7);
  }
  return c.image();
}

GrayImage bumpPaintTexture(int size, RandomStream& rng) {
  Canvas c(size, 0.22);
  c.noise(16, 0.04, rng);
  c.grain(0.1, rng);
  // Bright chevron-free stripes across the road (u), 8 per tile, as painted on speed bumps.
  const double stripe = size / 16.0;
  for (int i = 0; i < 8; ++i) c.rect(i * 2 * stripe, 0, stripe, size, 0.85);
  c.grain(0.06, rng);
  return c.image();
}

GrayImage facadeTexture(int size, int columns, int rows, double variation, RandomStream& rng) {
  Canvas c(size, 0.62);
  c.noise(32, 0.04 + 0.04 * variation, rng);
  c.grain(0.06, rng);
  const double cw = static_cast<double>(size) / columns;
  const double rh = static_cast<double>(size) / rows;
  for (int r = 0; r < rows; ++r) {
    c.rect(0, r * rh + rh * 0.9, size, rh * 0.06, 0.45);  // floor ledge
    for (int k = 0; k < columns; ++k) {
      const double x = k * cw + cw * 0.22;
      const double y = r * rh + rh * 0.2;
      const double w = cw * 0.56;
      const double h = rh * 0.55;
      c.rect(x - 3, y - 3, w + 6, h + 6, 0.85);  // frame
      const double glass = 0.15 + variation * uniform(rng, 0.0, 0.5);
      c.rect(x, y, w, h, glass);
      c.rect(x + w / 2 - 1.5, y, 3, h, 0.85);  // mullion
      if (variation > 0 && rng.uniform() < 0.4 * variation) {  // blinds half down
        c.rect(x, y, w, h * uniform(rng, 0.2, 0.7), uniform(rng, 0.55, 0.8));
      }
    }
  }
  return c.image();
}

GrayImage concreteTexture(int size, RandomStream& rng) {
  Canvas c(size, 0.55);
  c.noise(6, 0.08, rng);
  c.noise(48, 0.05, rng);
  c.grain(0.08, rng);
  const int panels = 4;
  for (int i = 0; i < panels; ++i) {
    c.rect(i * size / panels, 0, 3, size, 0.25);
    c.rect(0, i * size / panels, size, 3, 0.25);
  }
  for (int i = 0; i < 60; ++i) {  // stains and bolts
    c.ellipse(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 2, 14), uniform(rng, 2, 14),
              uniform(rng, 0.2, 0.8), 0.5);
  }
  return c.image();
}

GrayImage barkTexture(int size, RandomStream& rng) {
  Canvas c(size, 0.35);
  c.noise(8, 0.1, rng);
  for (int i = 0; i < 120; ++i) {
    c.rect(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 2, 6), uniform(rng, 20, 90),
           uniform(rng, 0.1, 0.5), 0.8);
  }
  c.grain(0.1, rng);
  return c.image();
}

GrayImage foliageTexture(int size, RandomStream& rng) {
  Canvas c(size, 0.3);
  c.noise(8, 0.1, rng);
  for (int i = 0; i < size * 2; ++i) {
    c.ellipse(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 2, 8), uniform(rng, 1.5, 5),
              uniform(rng, 0.1, 0.7));
  }
  c.grain(0.06, rng);
  return c.image();
}

GrayImage crateTexture(int size, RandomStream& rng) {
  Canvas c(size, 0.6);
  const int planks = 6;
  for (int i = 0; i < planks; ++i) {
    c.rect(0, i * size / planks, size, size / planks, uniform(rng, 0.45, 0.75));
    c.rect(0, i * size / planks, size, 3, 0.2);
  }
  c.noise(32, 0.06, rng);
  for (int i = 0; i < 10; ++i) {  // stencils
    const double x = uniform(rng, 0, size), y = uniform(rng, 0, size), r = uniform(rng, 8, 30);
    if (rng.uniform() < 0.5) {
      c.rect(x, y, r * 1.5, r, rng.uniform() < 0.5 ? 0.1 : 0.92);
    } else {
      c.ellipse(x, y, r, r, rng.uniform() < 0.5 ? 0.1 : 0.92);
    }
  }
  c.rect(0, 0, size, 8, 0.15);
  c.rect(0, 0, 8, size, 0.15);
  c.grain(0.06, rng);
  return c.image();
}

GrayImage vehicleTexture(int size, RandomStream& rng) {
  Canvas c(size, uniform(rng, 0.5, 0.85));
  c.noise(16, 0.03, rng);
  c.rect(0, size * 0.15, size, size * 0.3, 0.1);   // window band
  for (int i = 0; i < 4; ++i) c.rect(i * size / 4.0, size * 0.15, 6, size * 0.3, 0.5);  // pillars
  c.rect(0, size * 0.62, size, 5, 0.2);             // door line
  c.rect(0, size * 0.75, size, size * 0.05, 0.95);  // stripe
  c.rect(size * 0.1, size * 0.85, size * 0.15, size * 0.08, 0.95);  // plate / lights
  c.grain(0.04, rng);
  return c.image();
}

GrayImage clothesTexture(int size, RandomStream& rng) {
  Canvas c(size, uniform(rng, 0.2, 0.7));
  const int stripes = 6 + static_cast<int>(rng.uniform() * 6);
  for (int i = 0; i < stripes; i += 2) c.rect(0, i * size / stripes, size, size / stripes, uniform(rng, 0.1, 0.9));
  for (int i = 0; i < 20; ++i) {
    c.rect(uniform(rng, 0, size), uniform(rng, 0, size), uniform(rng, 5, 20), uniform(rng, 5, 20),
           uniform(rng, 0.0, 1.0));
  }
  c.grain(0.05, rng);
  return c.image();
}

}  // namespace gvins::sim::world
