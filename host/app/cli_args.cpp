#include "cli_args.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "../../shaders/shared/config.h"
#include "../../shaders/shared/push_constants.h"
#include "../../shaders/shared/spectral_tables.h"
#include "app/sampling_report.h"

namespace curtain {

std::string usageText() {
  return "usage:\n"
         "  curtain render [SCENE] [-o out.png] [--exr out.exr] [--size WxH] [--spp N]\n"
         "                 [--max-depth D] [--seed S] [--device NAME|INDEX] [--stats stats.json]\n"
         "                 [--sampler random|stratified|bluenoise] [--filter box|tent]\n"
         "                 [--target-error E] [--validation] [--quiet]\n"
         "                 [--env FILE.hdr|FILE.exr|none] [--env-intensity K] [--env-rotation DEG]\n"
         "                 [--exposure EV] [--tonemap clamp|pbr-neutral|aces|agx]\n"
         "                 [--sample-range FIRST:END --partial part.exr] [--time T]\n"
         "                 [--frame N --fps F] [--bvh-cache DIR] [--wavelength NM]\n"
         "  curtain merge PART.exr... [-o out.png] [--exr out.exr] [--report] [--allow-gaps]\n"
         "                 [--device NAME|INDEX] [--quiet]   (docs/scale_out.md)\n"
         "  curtain converge [SCENE] --out DIR [--samplers random,stratified,bluenoise]\n"
         "                 [--max-spp N] [--reference ref.exr] [--size WxH] [--max-depth D]\n"
         "                 [--seed S] [--device NAME|INDEX] [--validation]\n"
         "  curtain view [SCENE] [--size WxH] [--max-depth D] [--spp MAX] [--device NAME|INDEX]\n"
         "               [--spp-per-frame N] [--frames N] [--screenshot out.png] [--script events.txt]\n"
         "               [--validation]   (a window; F1 in it lists the keys)\n"
         "  curtain info [SCENE] [--device NAME|INDEX] [--bvh-cache DIR]\n"
         "SCENE is a .gltf/.glb, .json (Curtain), .nff or .obj file; without one, the built-in\n"
         "Whitted scene. See scenes/FORMAT.md. --env and its options apply to render, view and\n"
         "converge; a scene with no light gets a white sky of radiance 1 (docs/environment.md).\n";
}

Result<CliOptions> parseCommandLine(const std::vector<std::string>& args) {
  CliOptions o;
  if (args.empty()) return Error{"no command given\n" + usageText()};
  o.command = args[0];
  if (o.command == "-h" || o.command == "--help") o.command = "help";
  if (o.command == "--version") o.command = "version";
  if (o.command != "render" && o.command != "view" && o.command != "converge" && o.command != "info" &&
      o.command != "merge" && o.command != "help" && o.command != "version") {
    return Error{"unknown command '" + o.command + "'\n" + usageText()};
  }
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> Result<std::string> {
      if (i + 1 >= args.size()) return Error{a + ": missing value"};
      return args[++i];
    };
#define CURTAIN_VALUE(var)                  \
  Result<std::string> var = value();        \
  if (!var.ok()) return var.error();
    if (a == "-o" || a == "--output") {
      CURTAIN_VALUE(v) o.output = v.value();
      o.outputGiven = true;
    } else if (a == "--sample-range") {
      CURTAIN_VALUE(v)
      const std::string& t = v.value();
      const size_t colon = t.find(':');
      if (colon == std::string::npos) {
        return Error{"--sample-range: expected FIRST:END (samples FIRST to END-1), got '" + t + "'"};
      }
      auto first = parseUnsigned("--sample-range", t.substr(0, colon), 0, (1u << 20) - 1);
      if (!first.ok()) return first.error();
      auto end = parseUnsigned("--sample-range", t.substr(colon + 1), 1, 1u << 20);
      if (!end.ok()) return end.error();
      if (end.value() <= first.value()) {
        return Error{"--sample-range: " + t + " is empty (END must be greater than FIRST)"};
      }
      o.sampleRange = std::make_pair(first.value(), end.value());
    } else if (a == "--partial") {
      CURTAIN_VALUE(v) o.partial = v.value();
    } else if (a == "--bvh-cache") {
      CURTAIN_VALUE(v) o.bvhCache = v.value();
    } else if (a == "--time") {
      CURTAIN_VALUE(v)
      auto t = parseFiniteNumber("--time", v.value(), -1e9, 1e9);
      if (!t.ok()) return t.error();
      o.time = t.value();
    } else if (a == "--fps") {
      CURTAIN_VALUE(v)
      auto f = parsePositiveNumber("--fps", v.value());
      if (!f.ok()) return f.error();
      o.fps = f.value();
    } else if (a == "--frame") {
      CURTAIN_VALUE(v)
      auto n = parseUnsigned("--frame", v.value(), 0, 100000000);
      if (!n.ok()) return n.error();
      o.frame = n.value();
    } else if (a == "--allow-gaps") {
      o.allowGaps = true;
    } else if (a == "--report") {
      o.report = true;
    } else if (a == "--exr") {
      CURTAIN_VALUE(v) o.exr = v.value();
    } else if (a == "--stats") {
      CURTAIN_VALUE(v) o.stats = v.value();
    } else if (a == "--device") {
      CURTAIN_VALUE(v) o.device = v.value();
    } else if (a == "--size") {
      CURTAIN_VALUE(v)
      auto size = parseSize("--size", v.value());
      if (!size.ok()) return size.error();
      o.width = size->first;
      o.height = size->second;
    } else if (a == "--spp") {
      CURTAIN_VALUE(v)
      auto n = parseUnsigned("--spp", v.value(), 1, 1u << 20);
      if (!n.ok()) return n.error();
      o.spp = n.value();
    } else if (a == "--max-depth") {
      CURTAIN_VALUE(v)
      auto n = parseUnsigned("--max-depth", v.value(), 1, gpu::MAX_RAY_DEPTH_LIMIT);
      if (!n.ok()) return n.error();
      o.maxDepth = n.value();
    } else if (a == "--seed") {
      CURTAIN_VALUE(v)
      auto n = parseUnsigned("--seed", v.value(), 0, 0xFFFFFFFFu);
      if (!n.ok()) return n.error();
      o.seed = n.value();
    } else if (a == "--sampler") {
      CURTAIN_VALUE(v)
      auto kind = parseSamplerOption("--sampler", v.value());
      if (!kind.ok()) return kind.error();
      o.sampler = kind.value();
    } else if (a == "--filter") {
      CURTAIN_VALUE(v)
      auto filter = parsePixelFilter("--filter", v.value());
      if (!filter.ok()) return filter.error();
      o.pixelFilter = filter.value();
    } else if (a == "--frames" || a == "--spp-per-frame") {
      CURTAIN_VALUE(v)
      auto n = parseUnsigned(a, v.value(), 1, a == "--frames" ? 1000000 : 4096);
      if (!n.ok()) return n.error();
      (a == "--frames" ? o.frames : o.sppPerFrame) = n.value();
    } else if (a == "--target-error") {
      CURTAIN_VALUE(v)
      auto e = parsePositiveNumber("--target-error", v.value());
      if (!e.ok()) return e.error();
      o.targetError = e.value();
    } else if (a == "--exposure") {
      CURTAIN_VALUE(v)
      auto ev = parseFiniteNumber("--exposure", v.value(), -64.0, 64.0);
      if (!ev.ok()) return ev.error();
      o.exposureEv = ev.value();
    } else if (a == "--wavelength") {
      CURTAIN_VALUE(v)
      auto nm = parseFiniteNumber("--wavelength", v.value(), gpu::SPECTRAL_LAMBDA_MIN,
                                  gpu::SPECTRAL_LAMBDA_MAX);
      if (!nm.ok()) return nm.error();
      o.wavelengthNm = nm.value();
    } else if (a == "--tonemap") {
      CURTAIN_VALUE(v)
      const std::string& t = v.value();
      if (t == "clamp") o.tonemap = gpu::TONEMAP_CLAMP;
      else if (t == "pbr-neutral") o.tonemap = gpu::TONEMAP_PBR_NEUTRAL;
      else if (t == "aces") o.tonemap = gpu::TONEMAP_ACES;
      else if (t == "agx") o.tonemap = gpu::TONEMAP_AGX;
      else return Error{"--tonemap: expected clamp, pbr-neutral, aces or agx, got '" + t + "'"};
    } else if (a == "--env") {
      CURTAIN_VALUE(v) o.environment = v.value();
    } else if (a == "--env-intensity") {
      CURTAIN_VALUE(v)
      auto k = parseFiniteNumber("--env-intensity", v.value(), 0.0, 1e30);
      if (!k.ok()) return k.error();
      o.environmentIntensity = k.value();
    } else if (a == "--env-rotation") {
      CURTAIN_VALUE(v)
      auto deg = parseFiniteNumber("--env-rotation", v.value(), -1e6, 1e6);
      if (!deg.ok()) return deg.error();
      o.environmentRotationDegrees = deg.value();
    } else if (a == "--out") {
      CURTAIN_VALUE(v) o.outDir = v.value();
    } else if (a == "--reference") {
      CURTAIN_VALUE(v) o.reference = v.value();
    } else if (a == "--max-spp") {
      CURTAIN_VALUE(v)
      auto n = parseUnsigned("--max-spp", v.value(), 1, 1u << 16);
      if (!n.ok()) return n.error();
      // Measurements are taken at powers of two; another value would silently be rounded.
      if ((n.value() & (n.value() - 1)) != 0) return Error{"--max-spp: " + v.value() + " is not a power of two"};
      o.maxSpp = n.value();
    } else if (a == "--samplers") {
      CURTAIN_VALUE(v)
      o.samplers.clear();
      for (size_t start = 0; start <= v->size();) {
        size_t comma = std::min(v->find(',', start), v->size());
        auto kind = sampling::parseSamplerKind(v->substr(start, comma - start));
        if (!kind.ok()) return Error{"--samplers: " + kind.error().message};
        o.samplers.push_back(kind.value());
        start = comma + 1;
      }
    } else if (a == "--screenshot") {
      CURTAIN_VALUE(v) o.screenshot = v.value();
    } else if (a == "--script") {
      CURTAIN_VALUE(v) o.script = v.value();
    } else if (a == "--validation") {
      o.validation = true;
    } else if (a == "--quiet" || a == "-q") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return Error{"unknown option '" + a + "'\n" + usageText()};
    } else if (o.command == "merge") {
      o.inputs.push_back(a);
    } else if (!o.scene) {
      o.scene = a;
    } else {
      return Error{"more than one scene given ('" + *o.scene + "' and '" + a + "')"};
    }
#undef CURTAIN_VALUE
  }
  if (o.command != "view" && (o.frames || o.sppPerFrame || o.screenshot || o.script)) {
    return Error{"--frames, --spp-per-frame, --screenshot and --script are options of `curtain view`"};
  }
  if (o.command != "render" && o.targetError) return Error{"--target-error is an option of `curtain render`"};
  if (o.command != "converge" && (o.outDir || o.reference || o.maxSpp || !o.samplers.empty())) {
    return Error{"--out, --reference, --max-spp and --samplers are options of `curtain converge`"};
  }
  if (o.command == "converge" && !o.outDir) return Error{"converge: --out DIR is required"};
  if ((o.command == "info" || o.command == "help" || o.command == "version") &&
      (o.environment || o.environmentIntensity || o.environmentRotationDegrees)) {
    return Error{"--env, --env-intensity and --env-rotation are options of render, view and converge"};
  }
  if (o.command != "render" && (o.sampler || o.pixelFilter)) {
    return Error{"--sampler and --filter are options of `curtain render`"};
  }
  if (o.command != "render" && (o.sampleRange || o.partial || o.time || o.frame || o.fps)) {
    return Error{"--sample-range, --partial, --time, --frame and --fps are options of `curtain render`"};
  }
  if (o.command != "render" && o.command != "info" && o.bvhCache) {
    return Error{"--bvh-cache is an option of `curtain render` and `curtain info`"};
  }
  if (o.command != "merge" && (o.allowGaps || o.report)) {
    return Error{"--allow-gaps and --report are options of `curtain merge`"};
  }
  if (o.command == "merge" && o.inputs.empty()) return Error{"merge: no partial EXR files given"};
  if (o.time && (o.frame || o.fps)) return Error{"--time and --frame/--fps: give one or the other"};
  if (o.frame.has_value() != o.fps.has_value()) return Error{"--frame N needs --fps F (and --fps a --frame)"};
  if ((o.sampleRange || o.partial) && o.targetError) {
    return Error{"--target-error cannot be used with --sample-range or --partial (a partial holds "
                 "exactly its range)"};
  }
  return o;
}

std::optional<double> requestedTime(const CliOptions& o) {
  if (o.time) return o.time;
  if (o.frame && o.fps) return double(*o.frame) / *o.fps;
  return std::nullopt;
}

}  // namespace curtain
