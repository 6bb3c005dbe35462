// Helpers shared by the tests: rendering scene strings and running the radiant program.
#pragma once

#include "radiant/film.h"
#include "radiant/parser.h"
#include "radiant/scene.h"
#include "stat/plugin_checks.h"

#include <string>
#include <utility>
#include <vector>

namespace radiant {
struct CompareResult;
}

namespace radiant::test {

/// Renders a scene given as XML with `threads` threads; returns the developed film.
Image render_string(const std::string &xml, int threads = 0, const ParserOptions &opts = {});

/// A minimal scene: the given body inside <scene version="3.0.0">, with a box-filtered
/// `res`x`res` film, `spp` samples and a camera at (0, 0, 4) looking at the origin.
std::string scene_xml(const std::string &body, int res = 16, int spp = 4,
                      const std::string &integrator = "<integrator type=\"path\"/>");

/// `xml` inside <scene version="3.0.0">.
std::string in_scene(const std::string &xml);
/// The first shape of the scene in_scene(xml).
std::shared_ptr<Shape> shape(const std::string &xml);
/// The hit of a ray from `o` along `d` in `scene`, or in the scene in_scene(xml).
SurfaceInteraction hit(const Scene &scene, Point3f o, Vector3f d);
SurfaceInteraction hit(const std::string &xml, Point3f o, Vector3f d);

/// Mean and standard error of channel `c` over the pixels of an image (the pixels taken as
/// independent estimates of one value).
std::pair<double, double> channel_mean(const Image &img, int c);

struct RunResult {
    int exit_code;
    std::string output;
};
/// Runs the radiant program with `args` (stdout and stderr together); `env` is prefixed to
/// the command line ("NAME=value ").
RunResult run_radiant(const std::string &args, const std::string &env = {});

/// Expects every check of a `check_plugin` table to pass, except "info" lines and the checks
/// named in `skips`, which must be skipped; a table without a passed check fails.
void expect_passes(const std::vector<CheckResult> &results,
                   const std::vector<std::string> &skips = {});

/// Starts the radiant program with `args` (no shell) and returns its pid once it has rendered
/// for about a second: its worker threads exist only then, and a slow start (a sanitizer build)
/// must not turn a signal into a kill before the handler is set.
int start_rendering(const std::vector<std::string> &args);
/// Scene `name` of scenes/validation/list.txt rendered at the reference test's spp (seed 1,
/// moments on) with `defines` added, compared with its reference at the reference suite's
/// Šidák-corrected level: how a deliberate error fitted to one scene is shown to fail. A
/// non-empty `from` is replaced by `to` in the scene's text first.
CompareResult compare_with_reference(const std::string &name,
                                     const std::map<std::string, std::string> &defines,
                                     const std::string &from = {}, const std::string &to = {});

/// Writes `text` to a fresh file in the test's temporary folder; returns its path.
std::string write_temp(const std::string &name, const std::string &text);

} // namespace radiant::test
