// A plug-in built out of tree against the installed SDK (find_package(polywear)) is
// found through POLYWEAR_PLUGIN_PATH and runs, without rebuilding polywear.
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

TEST(SdkOutOfTree, InstalledSdkBuildsAPluginThatPolywearLoads) {
  test::TempDir work("sdk");
  const fs::path prefix = work / "prefix";
  const fs::path build = work / "build";
  const std::string cmake = CMAKE_COMMAND_PATH;

  auto install = test::runProgram(
      {cmake, "--install", test::buildDir().string(), "--prefix", prefix.string()});
  ASSERT_EQ(install.exit_status, 0) << install.out << install.err;
  ASSERT_TRUE(fs::exists(prefix / "lib" / "cmake" / "polywear" / "polywearConfig.cmake"));

  auto configure =
      test::runProgram({cmake, "-S", OUT_OF_TREE_SOURCE_DIR, "-B", build.string(),
                        "-DCMAKE_PREFIX_PATH=" + prefix.string(), "-DCMAKE_BUILD_TYPE=Release"});
  ASSERT_EQ(configure.exit_status, 0) << configure.out << configure.err;
  auto compile = test::runProgram({cmake, "--build", build.string()});
  ASSERT_EQ(compile.exit_status, 0) << compile.out << compile.err;
  ASSERT_TRUE(fs::exists(build / "plugins" / "polywear_external_linear.so"));

  // The installed program, with the plug-in folder in the environment.
  const std::string exe = (prefix / "bin" / "polywear").string();
  auto listed = test::runProgram({exe, "plugins", "--json", "--check"},
                                 {{"POLYWEAR_PLUGIN_PATH", (build / "plugins").string()}});
  ASSERT_EQ(listed.exit_status, 0) << listed.out << listed.err;
  const Json j = Json::parse(listed.out);
  bool found = false;
  for (const Json& p : j["plugins"]) {
    if (p["name"] != "external_linear") continue;
    found = true;
    EXPECT_EQ(p["kind"], "contact");
    EXPECT_EQ(p["version"], "0.1.0");
    EXPECT_EQ(p["check"], "ok");  // instantiated with its defaults and called once
    EXPECT_EQ(p["parameters"][0]["name"], "creep_stiffness_N");
  }
  EXPECT_TRUE(found) << listed.out;
}

}  // namespace
}  // namespace polywear
