// The extraction cache: keyed by content, reused while present, and safe when several imports extract the same FMU
// at once (each extracts into a folder of its own and renames it into place; the losers use the winner's).
#include <thread>

#include "fmu_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using fmu_test::reference_fmu;

fs::path fresh_cache(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("marops-fmu-cache-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

}  // namespace

TEST(FmuCache, KeyFollowsTheContent) {
  const std::string a = reference_fmu(2, "Dahlquist"), b = reference_fmu(3, "Dahlquist");
  FMU_OR_SKIP(a);
  const fs::path copy = fresh_cache("key");
  fs::create_directories(copy);
  fs::copy_file(a, copy / "renamed.fmu");
  EXPECT_EQ(marops::fmi::cache_key(a), marops::fmi::cache_key((copy / "renamed.fmu").string()));  // name-independent
  EXPECT_NE(marops::fmi::cache_key(a), marops::fmi::cache_key(b));
  fs::remove_all(copy);
}

TEST(FmuCache, AnExtractedFmuIsReused) {
  const std::string path = reference_fmu(3, "Feedthrough");
  FMU_OR_SKIP(path);
  const fs::path cache = fresh_cache("reuse");
  marops::fmi::ImportOptions options;
  options.cache_directory = cache.string();
  marops::fmi::import_fmu(path, options);
  const fs::path folder = cache / marops::fmi::cache_key(path);
  ASSERT_TRUE(fs::exists(folder / "modelDescription.xml"));
  const fs::path marker = folder / "sources" / "model.c";
  ASSERT_TRUE(fs::exists(marker));
  fs::remove(marker);  // a second import uses the folder as it is: it does not extract again
  marops::fmi::import_fmu(path, options);
  EXPECT_FALSE(fs::exists(marker));
  fs::remove_all(cache);
}

TEST(FmuCache, ConcurrentImportsOfOneFmuAllSucceed) {
  const std::string path = reference_fmu(3, "VanDerPol");
  FMU_OR_SKIP(path);
  const fs::path cache = fresh_cache("race");
  marops::fmi::ImportOptions options;
  options.cache_directory = cache.string();
  constexpr int n = 4;
  std::vector<std::string> errors(n);
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i) {
    threads.emplace_back([&, i] {
      try {
        auto c = marops::fmi::import_fmu(path, options);
        marops::SetupContext context;
        context.instance_name = "v" + std::to_string(i);
        c->setup(context);
        c->initialize();
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& e : errors) EXPECT_EQ(e, "");
  std::size_t folders = 0;
  for (const auto& entry : fs::directory_iterator(cache)) {
    ++folders;
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos) << "left behind: " << entry.path();
  }
  EXPECT_EQ(folders, 1u);
  fs::remove_all(cache);
}
