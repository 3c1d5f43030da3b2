// The organism configuration reader (testbench/organism/config.cc): values,
// overrides, and the file:line:column messages for bad files.
#include <gtest/gtest.h>

#include <string>
#include <systemc>

#include "orgsim/testbench/config.h"

namespace orgsim::testbench {
namespace {

ParseOptions options(std::vector<std::pair<std::string, std::string>> overrides = {}) {
  ParseOptions o;
  o.firmware_dirs.push_back(ORGSIM_TEST_FIRMWARE_DIR);
  o.overrides = std::move(overrides);
  return o;
}

const char* const kGood = R"(organism:
  name: pair
  seed: 7
  until: 2s
modules:
  - id: 1
    role: camera
    firmware: rt_hello.elf
    mac: 3a:15:02:56:44:41
    camera: {sensor: ov7670}
  - id: 2
    role: worker
    firmware: rt_hello.elf
    mac: 3a:15:02:56:44:42
    cclk: 250MHz
    sclk: 125MHz
links:
  - name: l1
    between: [1, switch.0]
  - name: l2
    between: [2, switch.3]
    rate: 10Mbit/s
    duplex: half
    drop: 0.01
switch:
  ports: 4
  forwarding_latency: 3us
faults:
  - {at: 1.5s, power_on: 2}
  - {at: 1s, power_off: 2}
)";

// Every message of the error, joined.
std::string errors_of(const std::string& text, const ParseOptions& o = options()) {
  try {
    parse_config(text, "cfg.yaml", o);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(OrganismConfig, ReadsModulesLinksSwitchAndFaults) {
  const OrganismConfig c = parse_config(kGood, "cfg.yaml", options());
  EXPECT_EQ(c.name, "pair");
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.until, sc_core::sc_time(2, sc_core::SC_SEC));
  ASSERT_EQ(c.modules.size(), 2u);
  EXPECT_EQ(c.modules[0].name, "m1");
  EXPECT_EQ(c.modules[0].camera_sensor, "ov7670");
  EXPECT_EQ(mac_text(c.modules[1].mac), "3a:15:02:56:44:42");
  EXPECT_EQ(c.modules[1].camera_sensor, "none");
  // 250 MHz from 25 MHz: MSEL 10, CSEL 1 (VCO 250 MHz), SSEL 2.
  EXPECT_EQ(c.modules[1].msel, 10u);
  EXPECT_EQ(c.modules[1].csel, 1u);
  EXPECT_EQ(c.modules[1].ssel, 2u);
  EXPECT_EQ(c.modules[0].msel, 20u);
  EXPECT_EQ(c.modules[0].ssel, 5u);
  ASSERT_EQ(c.links.size(), 2u);
  EXPECT_TRUE(c.links[0].b.on_switch);
  EXPECT_EQ(c.links[1].b.port, 3u);
  EXPECT_EQ(c.links[1].rate_mbps, 10u);
  EXPECT_FALSE(c.links[1].full_duplex);
  EXPECT_DOUBLE_EQ(c.links[1].drop_probability, 0.01);
  EXPECT_TRUE(c.switch_config.present);
  EXPECT_EQ(c.switch_config.ports, 4u);
  EXPECT_EQ(c.switch_config.properties.at("forwarding_latency"), "3us");
  // Faults sorted by time.
  ASSERT_EQ(c.faults.size(), 2u);
  EXPECT_EQ(c.faults[0].kind, FaultConfig::Kind::PowerOff);
  EXPECT_EQ(c.faults[1].kind, FaultConfig::Kind::PowerOn);
}

TEST(OrganismConfig, SetOverridesConfigurationKeysAndPassesModelProperties) {
  const OrganismConfig c = parse_config(kGood, "cfg.yaml",
                                        options({{"modules.2.cclk", "500MHz"},
                                                 {"modules.2.sclk", "100MHz"},
                                                 {"links.l2.drop", "0.5"},
                                                 {"organism.seed", "9"},
                                                 {"m1.core.quantum", "500ns"}}));
  EXPECT_EQ(c.modules[1].msel, 20u);
  EXPECT_DOUBLE_EQ(c.links[1].drop_probability, 0.5);
  EXPECT_EQ(c.seed, 9u);
  EXPECT_EQ(c.model_properties.at("m1.core.quantum"), "500ns");
}

TEST(OrganismConfig, UnknownKeySuggestsTheNearestWithItsPosition) {
  std::string text = kGood;
  text.replace(text.find("    cclk: 250MHz"), 16, "    clck: 250MHz");
  EXPECT_EQ(errors_of(text),
            "cfg.yaml:15:5: unknown key 'clck' in modules.2 (did you mean 'cclk'?)");
}

TEST(OrganismConfig, WrongTypeNamesTheKeyAndTheExpectedForm) {
  std::string text = kGood;
  text.replace(text.find("seed: 7"), 7, "seed: seven");
  EXPECT_EQ(errors_of(text),
            "cfg.yaml:3:9: organism.seed: expected a non-negative integer, not 'seven'");
}

TEST(OrganismConfig, MissingFirmwareIsReportedWhereItIsNamed) {
  std::string text = kGood;
  text.replace(text.find("firmware: rt_hello.elf"), 22, "firmware: nosuch.elf");
  const std::string e = errors_of(text);
  EXPECT_EQ(e.rfind("cfg.yaml:8:15: modules.1.firmware: firmware 'nosuch.elf' not found", 0), 0u)
      << e;
}

TEST(OrganismConfig, DuplicateMacAndLinkToMissingModule) {
  std::string text = kGood;
  text.replace(text.find("3a:15:02:56:44:42"), 17, "3a:15:02:56:44:41");
  text.replace(text.find("between: [2, switch.3]"), 22, "between: [5, switch.3]");
  EXPECT_EQ(errors_of(text),
            "cfg.yaml:11:5: modules.2.mac: MAC 3a:15:02:56:44:41 is already module 1's\n"
            "cfg.yaml:20:5: links.l2.between: there is no module 5 (modules: 1, 2)");
}

TEST(OrganismConfig, ImpossibleClocksAndLateFaults) {
  std::string text = kGood;
  text.replace(text.find("cclk: 250MHz"), 12, "cclk: 333MHz");
  text.replace(text.find("at: 1.5s"), 8, "at: 2.5s");
  const std::string e = errors_of(text);
  EXPECT_NE(e.find("cfg.yaml:15:11: modules.2.cclk: no PLL setting gives CCLK 333 MHz and SCLK 125 "
                   "MHz from CLKIN 25 MHz: CCLK must be CLKIN x MSEL / CSEL"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("faults: power_on 2 at 2500 ms lies after the end of the run (2 s)"),
            std::string::npos)
      << e;
}

TEST(OrganismConfig, SetWithAnUnknownModuleOrSection) {
  EXPECT_EQ(errors_of(kGood, options({{"modules.3.cclk", "1MHz"}})),
            "--set modules.3.cclk: no element with id or name '3' (did you mean '1'?)");
  EXPECT_EQ(errors_of(kGood, options({{"links.l3.rate", "10"}})),
            "--set links.l3.rate: no element with id or name 'l3' (did you mean 'l1'?)");
}

TEST(OrganismConfig, SyntaxErrorHasItsPosition) {
  EXPECT_EQ(errors_of("modules:\n  - id: 1\n   firmware: [x\n"),
            "cfg.yaml:3:4: end of sequence not found");
}

}  // namespace
}  // namespace orgsim::testbench

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
