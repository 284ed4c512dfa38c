// Replays a harness's kept inputs (tests/fuzz/corpus/TARGET): every one must be handled,
// a bad one with one InputError inside the harness; a crash, another exception or a
// sanitizer report fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

// CRATER_FUZZ_INPUTS=DIR replays DIR instead (a fuzzer's findings, to sort them out);
// CRATER_FUZZ_REPORT=1 prints what the reader said of each input.
TEST(FuzzCorpus, EveryKeptInputIsHandled) {
  namespace fs = std::filesystem;
  const char* other = std::getenv("CRATER_FUZZ_INPUTS");
  const fs::path corpus = other && *other ? fs::path(other) : fs::path(CRATER_FUZZ_CORPUS);
  std::vector<fs::path> inputs;
  for (const auto& e : fs::directory_iterator(corpus))
    if (e.is_regular_file()) inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  ASSERT_FALSE(inputs.empty()) << corpus << " holds no input";
  for (const fs::path& p : inputs) {
    SCOPED_TRACE(p.filename().string());
    if (std::getenv("CRATER_FUZZ_REPORT")) std::printf("%s\n", p.filename().c_str());
    std::ifstream in(p, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()));
  }
  std::printf("  %zu inputs of %s\n", inputs.size(), corpus.c_str());
}
