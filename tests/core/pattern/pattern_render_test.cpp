// The pattern as a printer or viewer shows it: the SVG rendered by librsvg (rsvg-convert) and the PDF
// by poppler (pdftoppm), both at 254 dpi (10 pixels per mm), measured in the pixels.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "core/pattern/draw_pattern.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_svg.h"
#include "pattern_fixtures.h"

namespace unfurl {
namespace {

constexpr double kPxPerMm = 10;  // 254 dpi

void save(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Width of the check square in mm: its coverage summed along the pixel row through its middle.
double check_square_width(const test::Rgb& img, const Pattern& p) {
  const double row_mm = p.bounds.max().y() - p.check_square.center().y();
  const int y = static_cast<int>(row_mm * kPxPerMm);
  double sum = 0;
  for (int x = 0; x < img.width; ++x) {
    const double a = test::coverage(img.at(x, y), check_square_colour());
    if (a > 0) sum += a;
  }
  return sum / kPxPerMm;
}

void expect_true_scale(const test::Rgb& img, const Pattern& p, const std::string& what) {
  EXPECT_NEAR(img.width / kPxPerMm, p.bounds.sizes().x(), 0.1) << what;
  EXPECT_NEAR(img.height / kPxPerMm, p.bounds.sizes().y(), 0.1) << what;
  const double w = check_square_width(img, p);
  std::cout << what << ": check square " << w << " mm wide\n";
  EXPECT_NEAR(w, 100.0, 0.1) << what;
}

void expect_piece_areas(const test::Rgb& img, const Pattern& p, const std::string& what) {
  for (size_t k = 0; k < p.pieces.size(); ++k) {
    const double mm2 = test::covered_pixels(img, piece_fill_colour(static_cast<int>(k))) / (kPxPerMm * kPxPerMm);
    std::cout << what << ": " << p.pieces[k].name << " " << mm2 << " mm2 drawn, " << p.pieces[k].flat_area << " flat\n";
    EXPECT_NEAR(mm2 / p.pieces[k].flat_area, 1.0, 2e-3) << what << " " << p.pieces[k].name;
  }
}

Pattern shoe_pattern() { return make_pattern(test::shoe_last_regions()); }

TEST(PatternSvg, RenderedByLibrsvgShowsTheCheckSquareAt100mmAndEachPieceAtItsFlatArea) {
  const Pattern p = shoe_pattern();
  const std::string svg = test::scratch("shoe.svg"), png = test::scratch("shoe_svg.png");
  save(svg, pattern_svg(p, {.annotations = false}));
  ASSERT_EQ(test::run("rsvg-convert --dpi-x 254 --dpi-y 254 -b white -o " + png + " " + svg), 0);
  const test::Rgb img = test::read_rgb(png);
  expect_true_scale(img, p, "svg");
  expect_piece_areas(img, p, "svg");
}

TEST(PatternSvg, CarriesItsSizeInMillimetres) {
  const Pattern p = shoe_pattern();
  const std::string s = pattern_svg(p);
  std::ostringstream w;
  w << "width=\"" << p.bounds.sizes().x();
  EXPECT_NE(s.find("mm\" height=\""), std::string::npos);
  EXPECT_NE(s.find(w.str().substr(0, 10)), std::string::npos) << s.substr(0, 400);
}

TEST(PatternPdf, RenderedByPopplerShowsTheCheckSquareAt100mmAndEachPieceAtItsFlatArea) {
  const Pattern p = shoe_pattern();
  const std::string pdf = test::scratch("shoe.pdf"), png = test::scratch("shoe_pdf");
  save(pdf, pattern_pdf(p, {}, {.annotations = false}));
  ASSERT_EQ(test::run("pdftoppm -r 254 -png -singlefile " + pdf + " " + png), 0);
  const test::Rgb img = test::read_rgb(png + ".png");
  expect_true_scale(img, p, "pdf");
  expect_piece_areas(img, p, "pdf");
}

TEST(PatternPdf, TiledOnA4PagesCoversThePatternWithOverlapAndKeepsTrueScale) {
  const Pattern p = shoe_pattern();
  PageOptions page;
  page.paper = PaperSize::a4;
  const PageTiling t = page_tiling(p.bounds.sizes(), page);
  ASSERT_GT(t.columns * t.rows, 1);  // the last's pattern is larger than one A4 page
  // every point of the pattern is on some page's printable area
  EXPECT_GE((t.columns - 1) * t.step_x + (210 - 20), p.bounds.sizes().x());
  EXPECT_GE((t.rows - 1) * t.step_y + (297 - 20), p.bounds.sizes().y());
  EXPECT_NEAR(t.step_x, 210 - 20 - 10, 1e-9);
  const std::string pdf = test::scratch("shoe_a4.pdf"), info = test::scratch("shoe_a4.txt");
  save(pdf, pattern_pdf(p, page, {.annotations = false}));  // no label on the square's row
  ASSERT_EQ(test::run("pdfinfo " + pdf + " > " + info), 0);
  std::ifstream in(info);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t pages_at = text.find("Pages:");
  ASSERT_NE(pages_at, std::string::npos) << text;
  EXPECT_EQ(std::stoi(text.substr(pages_at + 6)), t.columns * t.rows) << text;
  EXPECT_NE(text.find("595.276 x 841.89 pts (A4)"), std::string::npos) << text;
  // the page holding the check square's middle shows it at 100 mm
  const double cx = p.check_square.center().x() - p.bounds.min().x(), cy = p.bounds.max().y() - p.check_square.center().y();
  const int c = static_cast<int>((cx - 10) / t.step_x), r = static_cast<int>((cy - 10) / t.step_y);
  const int page_no = r * t.columns + c + 1;
  const std::string png = test::scratch("shoe_a4_page");
  ASSERT_EQ(test::run("pdftoppm -r 254 -png -singlefile -f " + std::to_string(page_no) + " -l " + std::to_string(page_no) + " " +
                      pdf + " " + png),
            0);
  const test::Rgb img = test::read_rgb(png + ".png");
  EXPECT_NEAR(img.width / kPxPerMm, 210, 0.1);
  const int y = static_cast<int>((cy - r * t.step_y + 10) * kPxPerMm);
  double sum = 0;
  for (int x = 0; x < img.width; ++x) {
    const double a = test::coverage(img.at(x, y), check_square_colour());
    if (a > 0) sum += a;
  }
  // the square may be cut by the page's edge: the part on this page, from its left edge to the page's
  const double left = p.check_square.min().x() - p.bounds.min().x() - c * t.step_x + 10;
  const double shown = std::min(210.0 - 10, left + 100) - std::max(10.0, left);
  EXPECT_NEAR(sum / kPxPerMm, shown, 0.1);
}

}  // namespace
}  // namespace unfurl
