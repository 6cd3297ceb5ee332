#include "app/cli/cli.hpp"

#include <iostream>
#include <sstream>

#include "app/cli/verbs.hpp"
#include "core/excerpt.hpp"
#include "core/io/file.hpp"

namespace continuum::cli {

bool isVerb(std::string_view arg) {
  return arg == "check" || arg == "fit" || arg == "bench";
}

std::string topLevelUsage() {
  return "usage: continuum [DOC] [--size WxH] [--view x0,y0,x1,y1] [--presentation]\n"
         "       continuum check [FILE|-] [--tol T]\n"
         "       continuum fit [FILE|-] [--param P] [--end E | --end E0,E1] [--closed | --open]\n"
         "       continuum render INPUT -o OUT.png [INPUT2 -o OUT2.png ...] [--size WxH] [--view ...] [layers]\n"
         "       continuum render --jobs LIST [options]\n"
         "       continuum replay DOC EVENTS -o OUT.continuum.json [--shots DIR]\n"
         "       continuum bench fit|drag FILE [--param P] [--end E] [--closed]\n"
         "       continuum bench edit FILE [--size WxH] [--view x0,y0,x1,y1] [--comb]\n"
         "       continuum VERB --help\n"
         "\n"
         "Without a verb, opens the editor on DOC (a .continuum.json document, or a spline or fit input,\n"
         "which is imported). Verbs run headless and never open a window:\n"
         "  check   classify every joint of a spline by its parametric (C) and geometric (G) continuity\n"
         "  fit     the C2 cubic spline through given points (parameterization, end conditions, closed)\n"
         "  render  draw inputs offscreen into PNGs (curves, knots, control polygon, combs, grid), many per process\n"
         "  replay  run a scripted gesture through the editor offscreen; write the document (and screenshots)\n"
         "  bench   timings of fit, of an incremental drag against a full re-solve, and of a drag in the editor\n";
}

int runVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  if (args.empty() || !isVerb(args[0])) {
    err << "continuum: unknown verb\n";
    return 2;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (args[0] == "check") return runCheck(rest, in, out, err);
    if (args[0] == "fit") return runFit(rest, in, out, err);
    if (args[0] == "bench") return runBench(rest, in, out, err);
  } catch (const std::exception& e) {
    err << args[0] << ": internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

std::optional<ParsedArgs> Verb::parse(const std::vector<std::string>& args, std::set<std::string> valued,
                                      const std::set<std::string>& switches) {
  valued.insert("max-input");
  auto parsed = parseArgs(args, valued, switches);
  if (!parsed) {
    exitCode_ = fail(parsed.error().message);
    return std::nullopt;
  }
  if (parsed->help) {
    out_ << usage_;
    exitCode_ = 0;
    return std::nullopt;
  }
  if (auto text = parsed->value("max-input")) {
    auto bytes = parseByteCount(*text);
    if (!bytes) {
      exitCode_ = fail("--max-input wants a size in bytes, optionally with K, M or G (1024-based), not '" +
                       core::excerpt(*text) + "'");
      return std::nullopt;
    }
    maxInputBytes_ = *bytes;
  }
  return std::move(*parsed);
}

core::Result<std::string> Verb::readOneInput(const ParsedArgs& args) const {
  if (args.positional.size() > 1)
    return core::Error{"expected at most one input file, got " + std::to_string(args.positional.size())};
  return read(args.positional.empty() ? "-" : args.positional[0]);
}

core::Result<std::string> Verb::read(const std::string& path) const {
  return readInput(path, in_, maxInputBytes_);
}

int Verb::fail(std::string_view message, int code) const {
  err_ << name_ << ": " << message << "\n";
  return code;
}

core::Result<std::string> readInput(const std::string& path, std::istream& in, std::size_t maxBytes) {
  if (path == "-") return core::readStream(in, "standard input", maxBytes);
  // core::readFile names the path and the system's reason (a directory, a missing file, no permission).
  return core::readFile(path, maxBytes);
}

}  // namespace continuum::cli
