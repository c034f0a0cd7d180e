// libFuzzer harness: the experiment config loader with --set overrides, and
// its round trip. The input is YAML text, optionally followed by a line
// "#overrides" and one `key=value` override per line (ParseOverride), e.g.
//
//   motion: {trim_start_s: 1}
//   #overrides
//   fit.limits.velocity.scale=0.8
//
// ConfigError is the expected rejection. An accepted config must survive
// ParseConfig(ResolvedConfigYaml(config)) (config.h): the reparsed config's
// resolved YAML must be byte-identical, and the reparse must not throw.
// Relative paths resolve against the source root, so the default model and
// scene exist; nothing is written.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "fuzz_check.h"

namespace {

constexpr char kOverridesLine[] = "#overrides";
constexpr char kOrigin[] = "fuzz.yaml";

// Splits the input into the YAML text and the override lines after the first
// line that is exactly kOverridesLine; empty override lines are skipped.
void Split(const std::string& input, std::string* yaml, std::vector<std::string>* override_lines) {
  size_t start = 0;
  while (start <= input.size()) {
    size_t end = input.find('\n', start);
    if (end == std::string::npos) end = input.size();
    std::string line = input.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == kOverridesLine) {
      *yaml = input.substr(0, start);
      for (size_t p = end + 1; p <= input.size();) {
        size_t e = input.find('\n', p);
        if (e == std::string::npos) e = input.size();
        if (e > p) override_lines->push_back(input.substr(p, e - p));
        p = e + 1;
      }
      return;
    }
    start = end + 1;
  }
  *yaml = input;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string yaml;
  std::vector<std::string> lines;
  Split(input, &yaml, &lines);
  const std::string root = odori::SourceRoot();

  odori::ExperimentConfig config;
  try {
    std::vector<odori::ConfigOverride> overrides;
    for (const std::string& line : lines) overrides.push_back(odori::ParseOverride(line));
    config = odori::ParseConfig(yaml, kOrigin, root, overrides);
  } catch (const odori::ConfigError& e) {
    return FuzzRejected(e.what());  // the expected outcome for a bad config
  }

  // round trip: no exception is expected here, not even ConfigError
  const std::string first = odori::ResolvedConfigYaml(config);
  const odori::ExperimentConfig again = odori::ParseConfig(first, kOrigin, root);
  const std::string second = odori::ResolvedConfigYaml(again);
  if (first != second) {
    std::fprintf(stderr, "config round trip differs\n--- ResolvedConfigYaml(ParseConfig(input)):\n%s\n"
                 "--- ResolvedConfigYaml(ParseConfig(that)):\n%s\n", first.c_str(), second.c_str());
    std::abort();
  }
  return 0;
}
