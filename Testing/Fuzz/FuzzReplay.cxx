/**
 * @file  FuzzReplay.cxx
 * @brief Runs files (or every file of folders) through LLVMFuzzerTestOneInput
 *        (FuzzScene.cxx) without libFuzzer: any compiler, one test in ctest.
 *
 * Usage: ShaftRadiosityFuzzReplay PATH... ; exits 0 when every input ran (a crash is
 * the failure), 2 when a path cannot be read.
 */
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  LLVMFuzzerInitialize(&argc, &argv);
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i)
  {
    const fs::path p(argv[i]);
    std::error_code ec;
    if (fs::is_directory(p, ec))
    {
      for (const auto& entry : fs::directory_iterator(p))
      {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name[0] != '.' && name.rfind("README", 0) != 0)
        {
          files.push_back(entry.path());
        }
      }
    }
    else if (fs::is_regular_file(p, ec))
    {
      files.push_back(p);
    }
    else
    {
      std::fprintf(stderr, "cannot read %s\n", argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files)
  {
    std::ifstream s(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(s)), {});
    std::printf("%s (%zu bytes)\n", f.filename().c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs ran\n", files.size());
  return 0;
}
