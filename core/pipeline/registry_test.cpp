#include "pipeline/registry.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace agrimap::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(Registry, LoadsGoodPluginsAndReportsBadOnesByPathAndReason) {
  const fs::path dir = fs::temp_directory_path() / ("agrimap_registry_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path built = fs::path(AGRIMAP_BINARY_DIR) / "tests" / "plugins";
  fs::copy_file(built / "test_good.so", dir / "a_good.so", fs::copy_options::overwrite_existing);
  fs::copy_file(built / "test_bad_version.so", dir / "b_bad_version.so",
                fs::copy_options::overwrite_existing);
  fs::copy_file(built / "test_bad_abi.so", dir / "b_bad_abi.so",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "c_garbage.so") << "not an ELF file";
  std::ofstream(dir / "readme.txt") << "ignored: not a .so";

  PluginRegistry registry;
  EXPECT_EQ(registry.load_directory(dir.string()), 1u);
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins()[0].info.id, "test_good");
  auto def = registry.find_pipeline("test_good_pipeline");
  ASSERT_NE(def, nullptr);
  EXPECT_EQ(def->plugin_id, "test_good");
  EXPECT_EQ(def->params.size(), 1u);

  ASSERT_EQ(registry.failures().size(), 3u);
  EXPECT_EQ(registry.failures()[0].path, (dir / "b_bad_abi.so").string());
  EXPECT_NE(registry.failures()[0].reason.find("rebuild it"), std::string::npos);
  EXPECT_EQ(registry.failures()[1].path, (dir / "b_bad_version.so").string());
  EXPECT_EQ(registry.failures()[1].reason, "plugin API version 2, this agrimap needs 1");
  EXPECT_EQ(registry.failures()[2].path, (dir / "c_garbage.so").string());
  EXPECT_FALSE(registry.failures()[2].reason.empty());

  // The same plugin twice is refused by id.
  EXPECT_FALSE(registry.load_file((dir / "a_good.so").string()));
  EXPECT_NE(registry.failures().back().reason.find("already loaded"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Registry, MissingDirectoryIsAFailureNotACrash) {
  PluginRegistry registry;
  EXPECT_EQ(registry.load_directory("/nonexistent/agrimap/plugins"), 0u);
  ASSERT_EQ(registry.failures().size(), 1u);
  EXPECT_EQ(registry.failures()[0].reason, "plugin directory does not exist");
}

TEST(Registry, ShippedPluginsAreFoundBesideTheExecutableNotTheWorkingDirectory) {
  // The test runs from build/tests/: its plugin folder is build/lib/agrimap/plugins.
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(default_plugin_dir(),
            (exe.parent_path().parent_path() / "lib" / "agrimap" / "plugins").string());
  const fs::path cwd = fs::current_path();
  fs::current_path("/");
  EXPECT_EQ(default_plugin_dir(),
            (exe.parent_path().parent_path() / "lib" / "agrimap" / "plugins").string());
  fs::current_path(cwd);
}

TEST(Registry, PluginPathKeepsAbsoluteFoldersAndRejectsWorkingDirectoryEntries) {
  const PluginPath p = plugin_path_dirs("/opt/a::plugins:/home/u/.agrimap/plugins:./x");
  EXPECT_EQ(p.dirs, (std::vector<std::string>{"/opt/a", "/home/u/.agrimap/plugins"}));
  EXPECT_EQ(p.rejected, (std::vector<std::string>{"", "plugins", "./x"}));
  EXPECT_TRUE(plugin_path_dirs("").dirs.empty());
  EXPECT_TRUE(plugin_path_dirs("").rejected.empty());
  EXPECT_EQ(plugin_path_dirs("/a:").rejected, (std::vector<std::string>{""}));
}

TEST(Registry, RelativePluginPathEntryIsAFailureWithItsReason) {
  const fs::path dir = fs::temp_directory_path() / ("agrimap_ppath_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path built = fs::path(AGRIMAP_BINARY_DIR) / "tests" / "plugins";
  fs::copy_file(built / "test_good.so", dir / "good.so", fs::copy_options::overwrite_existing);
  setenv("AGRIMAP_PLUGIN_PATH", (dir.string() + ":lib").c_str(), 1);
  PluginRegistry registry;
  registry.load_installed();
  unsetenv("AGRIMAP_PLUGIN_PATH");
  EXPECT_NE(registry.find_pipeline("test_good_pipeline"), nullptr);  // added to the shipped ones
  ASSERT_FALSE(registry.failures().empty());
  EXPECT_EQ(registry.failures().back().path, "lib");
  EXPECT_NE(registry.failures().back().reason.find("never loads plugins from the working"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::pipeline
