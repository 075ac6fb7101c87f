// libFuzzer target of the scene reader (slope::read_scene_text), built with clang and
// ASan + UBSan by run_fuzz.sh, with toml++ compiled header-only so that the parser is
// instrumented too. A scene either reads or is refused with SceneError; anything else (a crash,
// a sanitizer report, another exception) is a finding.
#include "scene.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const slope::Scene s = slope::read_scene_text(text, "fuzz.toml");
    (void)s.height();
  } catch (const slope::SceneError&) {
    // refused with a message naming the key: the documented outcome for bad input
  }
  return 0;
}
