#include "image_support.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

namespace continuum::imagetest {

std::string exePath() {
  return CONTINUUM_EXE;
}
std::string outputDir() {
  return CONTINUUM_IMAGE_OUTPUT_DIR;
}
std::string goldenDir() {
  return CONTINUUM_GOLDEN_DIR;
}
std::string dataDir() {
  return CONTINUUM_IMAGE_DATA_DIR;
}
std::string examplesDir() {
  return CONTINUUM_EXAMPLES_DIR;
}

std::string writeOutputFile(const std::string& name, const std::string& text) {
  const std::string path = outputDir() + "/" + name;
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  return path;
}

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {};
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

RenderRun runRender(const std::string& name, const std::string& input, const std::vector<std::string>& options,
                    const std::string& stdinText) {
  RenderRun run;
  run.path = outputDir() + "/" + name + ".png";
  std::remove(run.path.c_str());
  std::vector<std::string> args{"render", input, "-o", run.path};
  args.insert(args.end(), options.begin(), options.end());
  std::ostringstream command;
  command << "continuum";
  for (const std::string& a : args) command << ' ' << a;
  if (!stdinText.empty()) command << " < (stdin, " << stdinText.size() << " bytes)";
  run.command = command.str();
  run.process = test::runProcess(exePath(), args, stdinText);
  if (run.process.exitCode == 0) {
    auto image = render::readPng(run.path);
    if (image) run.image = std::move(*image);
  }
  return run;
}

std::string describe(const RenderRun& run) {
  std::ostringstream s;
  s << "exit " << run.process.exitCode << (run.process.timedOut ? " (timed out)" : "") << "; stderr: '"
    << run.process.err << "'; command: " << run.command;
  return s.str();
}

PixelMapping::PixelMapping(double x0, double y0, double x1, double y1, int width, int height)
    : x0_(x0), y0_(y0), x1_(x1), y1_(y1), width_(width), height_(height) {
  // Enlarge about the centre along the axis that is too short for W:H.
  const double w = x1 - x0, h = y1 - y0;
  if (w * height > h * width) {
    const double half = 0.5 * w * height / width, cy = 0.5 * (y0 + y1);
    y0_ = cy - half;
    y1_ = cy + half;
  } else if (w * height < h * width) {
    const double half = 0.5 * h * width / height, cx = 0.5 * (x0 + x1);
    x0_ = cx - half;
    x1_ = cx + half;
  }
}

Vec2 PixelMapping::pixelCentre(int c, int r) const {
  return {x0_ + (c + 0.5) * (x1_ - x0_) / width_, y1_ - (r + 0.5) * (y1_ - y0_) / height_};
}

Vec2 PixelMapping::toPixel(Vec2 world) const {
  return {(world.x - x0_) / (x1_ - x0_) * width_, (y1_ - world.y) / (y1_ - y0_) * height_};
}

double darkness(Rgb p) {
  return (255.0 - std::min({p[0], p[1], p[2]})) / 255.0;
}

}  // namespace continuum::imagetest
