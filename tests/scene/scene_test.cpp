#include "quatviz/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quatviz/core/error.hpp"
#include "quatviz/scene/shapes.hpp"

namespace qv {
namespace {

Figure one_panel() {
  Figure f;
  Panel p;
  p.title = "ball";
  Polyline l;
  l.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}};
  l.tag = "orbit";
  p.lines.push_back(l);
  f.panels.push_back(p);
  return f;
}

std::string error_of(const Figure& f) {
  try {
    validate(f);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

TEST(Figure, AValidFigurePasses) { EXPECT_NO_THROW(validate(one_panel())); }

TEST(Figure, ANonFinitePointIsNamedWithItsPanelAndTag) {
  Figure f = one_panel();
  f.panels[0].lines[0].points[1][2] = std::numeric_limits<float>::quiet_NaN();
  const std::string e = error_of(f);
  EXPECT_NE(e.find("panel 1 'ball'"), std::string::npos) << e;
  EXPECT_NE(e.find("polyline 1 'orbit'"), std::string::npos) << e;
  EXPECT_NE(e.find("point 2"), std::string::npos) << e;
}

TEST(Figure, PerPointListsMustBeOneOrOnePerPoint) {
  Figure f = one_panel();
  f.panels[0].lines[0].colors = {palette::kInk, palette::kInk};
  EXPECT_NE(error_of(f).find("2 colours for 3 points"), std::string::npos) << error_of(f);
  f = one_panel();
  f.panels[0].lines[0].widths = {1, 2, -3};
  EXPECT_NE(error_of(f).find("width"), std::string::npos);
  f = one_panel();
  Spheres s;
  s.centers = {{{0, 0, 0}}, {{1, 1, 1}}};
  s.radii = {0.1f, 0.2f, 0.3f};
  f.panels[0].spheres.push_back(s);
  EXPECT_NE(error_of(f).find("3 radii for 2 points"), std::string::npos) << error_of(f);
}

TEST(Figure, ViewportsMustLieInTheUnitSquare) {
  Figure f = one_panel();
  f.panels[0].viewport = {0.5f, 0, 0.7f, 1};
  EXPECT_NE(error_of(f).find("viewport"), std::string::npos);
  f.panels[0].viewport = {0, 0, 0, 1};
  EXPECT_NE(error_of(f).find("viewport"), std::string::npos);
  EXPECT_NE(error_of(Figure{}).find("no panels"), std::string::npos);
}

TEST(Figure, ChartSeriesNeedEqualLengthsAndFiniteValues) {
  Figure f = one_panel();
  Chart c;
  c.series.push_back({"speed", {0, 1, 2}, {1, 2}, palette::kInk, 2});
  f.panels[0].chart = c;
  EXPECT_NE(error_of(f).find("3 x values but 2 y values"), std::string::npos) << error_of(f);
  f.panels[0].chart->series[0].y = {1, std::numeric_limits<float>::infinity(), 0};
  EXPECT_NE(error_of(f).find("'speed': value 2 is not finite"), std::string::npos) << error_of(f);
}

TEST(Figure, BrokenMeshesAreReportedThroughValidate) {
  Figure f = one_panel();
  MeshItem m{sphere_mesh({}, 1.0f, 8, 4), {}, 1.0f, true, "ball"};
  m.mesh.triangles.push_back({0, 1, 99999});
  f.panels[0].meshes.push_back(m);
  EXPECT_NE(error_of(f).find("mesh 1 'ball'"), std::string::npos) << error_of(f);
}

TEST(Layout, AGridTilesTheUnitSquareWithoutOverlap) {
  for (int n = 1; n <= 7; ++n)
    for (int columns = 1; columns <= 4; ++columns) {
      Figure f;
      f.panels.resize(std::size_t(n));
      layout_grid(f, columns);
      double area = 0;
      for (std::size_t i = 0; i < f.panels.size(); ++i) {
        const Rect& a = f.panels[i].viewport;
        area += a.width * a.height;
        EXPECT_LE(a.x + a.width, 1.0f + 1e-6f);
        EXPECT_LE(a.y + a.height, 1.0f + 1e-6f);
        for (std::size_t j = 0; j < i; ++j) {
          const Rect& b = f.panels[j].viewport;
          const bool apart = a.x + a.width <= b.x + 1e-6f || b.x + b.width <= a.x + 1e-6f ||
                             a.y + a.height <= b.y + 1e-6f || b.y + b.height <= a.y + 1e-6f;
          EXPECT_TRUE(apart) << n << " panels, " << columns << " columns: " << i << " overlaps " << j;
        }
      }
      EXPECT_LE(area, 1.0 + 1e-6);
      EXPECT_NO_THROW(validate(f));
    }
}

TEST(Finders, FindByTag) {
  const Figure f = one_panel();
  EXPECT_EQ(find_line(f.panels[0], "orbit"), &f.panels[0].lines[0]);
  EXPECT_EQ(find_line(f.panels[0], "nothing"), nullptr);
  EXPECT_EQ(find_spheres(f.panels[0], "orbit"), nullptr);
}

}  // namespace
}  // namespace qv
