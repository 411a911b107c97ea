// The plug-in loader refuses bad libraries with a message that names the file and the
// reason, and instantiates good ones (ARCHITECTURE §3).
#include <gtest/gtest.h>

#include "core/schema.h"
#include "plugins/plugin_host.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

fs::path fixture(const std::string& folder) {
  return fs::path(ABI_FIXTURE_DIR) / folder;
}

std::string refusalsText(const PluginHost& host) {
  std::string s;
  for (const PluginRefusal& r : host.refusals()) s += r.file.string() + ": " + r.reason + "\n";
  return s;
}

TEST(PluginLoader, LoadsAGoodPluginAndCreatesIt) {
  PluginHost host({fixture("good")});
  ASSERT_TRUE(host.refusals().empty()) << refusalsText(host);
  const PluginInfo* info = host.find(PluginKind::Contact, "fixture_good");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->version, "1.2.3");
  EXPECT_EQ(info->summary, "loader fixture: a good plug-in");
  EXPECT_EQ(info->file.filename(), "fixture_good.so");

  Json section = {{"plugin", "fixture_good"}};
  Diagnostics diag;
  host.validateSection(PluginKind::Contact, section, "/contact", diag, SchemaContext{});
  ASSERT_TRUE(diag.empty());
  EXPECT_EQ(section["params"]["stiffness_N"], 1e7);  // default filled in

  ContactHandle c = host.createContact(section);
  ContactInput in;
  in.normal_force_N = 1000.0;
  in.creepage.longitudinal = 1e-3;
  ContactOutput out;
  c.check(c->solve(in, out, nullptr), "solve");
  EXPECT_DOUBLE_EQ(out.force_longitudinal_N,
                   -1e4);  // Kalker sign: positive creepage, negative force
}

TEST(PluginLoader, RefusesAWrongAbiVersionNamingExpectedAndFound) {
  PluginHost host({fixture("bad_abi")});
  ASSERT_EQ(host.refusals().size(), 1u);
  const PluginRefusal& r = host.refusals()[0];
  EXPECT_EQ(r.file.filename(), "fixture_bad_abi.so");
  EXPECT_EQ(r.reason, "plug-in ABI version mismatch: expected " + std::to_string(kAbiVersion) +
                          ", found " + std::to_string(kAbiVersion + 98) +
                          " (rebuild the plug-in against this polywear SDK)");
  EXPECT_EQ(host.find(PluginKind::Contact, "fixture_bad_abi"), nullptr);
}

TEST(PluginLoader, RefusesALibraryWithoutTheEntryPoint) {
  PluginHost host({fixture("no_entry")});
  ASSERT_EQ(host.refusals().size(), 1u);
  EXPECT_EQ(host.refusals()[0].file.filename(), "fixture_no_entry.so");
  EXPECT_NE(
      host.refusals()[0].reason.find("no 'polywear_plugin' entry point: not a polywear plug-in"),
      std::string::npos)
      << host.refusals()[0].reason;
  EXPECT_TRUE(host.plugins().empty());
}

TEST(PluginLoader, RefusesADuplicateNameAndWillNotPickOne) {
  PluginHost host({fixture("duplicate")});
  ASSERT_EQ(host.refusals().size(), 1u) << refusalsText(host);
  EXPECT_NE(
      host.refusals()[0].reason.find("duplicate plug-in name 'fixture_dup': already provided by "),
      std::string::npos);
  try {
    host.require(PluginKind::Contact, "fixture_dup", "/contact/plugin");
    FAIL() << "a duplicated name must not resolve";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(
        msg.find(
            "/contact/plugin: plug-in name 'fixture_dup' is provided by more than one library: "),
        std::string::npos)
        << msg;
    EXPECT_NE(msg.find("fixture_dup_a.so"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fixture_dup_b.so"), std::string::npos) << msg;
  }
}

TEST(PluginLoader, LoadingTheSameFileTwiceIsANoOp) {
  PluginHost host({fixture("good"), fixture("good")});
  EXPECT_TRUE(host.refusals().empty()) << refusalsText(host);
  EXPECT_EQ(host.plugins().size(), 1u);
  EXPECT_TRUE(host.load(fixture("good") / "fixture_good.so"));
  EXPECT_EQ(host.plugins().size(), 1u);
}

TEST(PluginLoader, AFactoryThatThrowsIsReportedWithPluginNameAndFile) {
  PluginHost host({fixture("throwing")});
  ASSERT_TRUE(host.refusals().empty()) << refusalsText(host);
  Json section = {{"plugin", "fixture_throws"}, {"params", {{"stiffness_N", 1.0}}}};
  try {
    host.createContact(section);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("contact plug-in 'fixture_throws' ("), std::string::npos) << msg;
    EXPECT_NE(msg.find("fixture_throwing.so): could not be created: fixture failure: the factory "
                       "was told to throw"),
              std::string::npos)
        << msg;
  }
}

TEST(PluginLoader, UnknownNameListsTheAvailableOnesOfThatKind) {
  PluginHost host({fixture("good"), fixture("throwing")});
  try {
    host.require(PluginKind::Contact, "fixture_godo", "/contact/plugin");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "/contact/plugin: unknown contact plug-in 'fixture_godo'; did you mean 'fixture_good'?; "
        "available: fixture_good, fixture_throws");
  }
  try {
    host.require(PluginKind::Wear, "fixture_good", "/wear/plugin");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "/wear/plugin: unknown wear plug-in 'fixture_good'; no wear plug-ins were found "
                 "('fixture_good' is a contact plug-in)");
  }
}

TEST(PluginLoader, ParametersAreCheckedAgainstThePluginSchema) {
  PluginHost host({fixture("good")});
  Json section = {{"plugin", "fixture_good"}, {"params", {{"stiffness_N", -5.0}, {"stifness", 1}}}};
  Diagnostics diag;
  host.validateSection(PluginKind::Contact, section, "/contact", diag, SchemaContext{});
  ASSERT_EQ(diag.size(), 2u);
  EXPECT_EQ(diag.items()[0].str(),
            "/contact/params/stiffness_N: got -5 N, allowed range (0, inf) N");
  EXPECT_EQ(diag.items()[1].str(),
            "/contact/params/stifness: unknown key; did you mean 'stiffness_N'?");
}

TEST(PluginLoader, PluginsCommandPrintsSchemaAndRefusals) {
  const auto r = test::runPolywear({"--plugin-path", fixture("good").string(), "--plugin-path",
                                    fixture("bad_abi").string(), "plugins", "--json"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json j = Json::parse(r.out);
  bool found = false;
  for (const Json& p : j["plugins"]) {
    if (p["name"] != "fixture_good") continue;
    found = true;
    EXPECT_EQ(p["kind"], "contact");
    EXPECT_EQ(p["version"], "1.2.3");
    EXPECT_NE(p["file"].get<std::string>().find("fixture_good.so"), std::string::npos);
    EXPECT_EQ(p["summary"], "loader fixture: a good plug-in");
    ASSERT_EQ(p["parameters"].size(), 1u);
    const Json& prm = p["parameters"][0];
    EXPECT_EQ(prm["name"], "stiffness_N");
    EXPECT_EQ(prm["type"], "number");
    EXPECT_EQ(prm["default"], 1e7);
    EXPECT_EQ(prm["range"], "(0, inf) N");
    EXPECT_EQ(prm["unit"], "N");
  }
  EXPECT_TRUE(found) << r.out;
  ASSERT_EQ(j["refused"].size(), 1u);
  EXPECT_NE(j["refused"][0]["reason"].get<std::string>().find("ABI version mismatch"),
            std::string::npos);
  EXPECT_NE(r.err.find("polywear: warning: refused "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace polywear
