#include "cli/cli_args.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(CliArgsTest, RunWithEveryOption) {
  const CliArgs cli = ParseCliArgs({"run", "experiments/demo.yaml", "--out", "/tmp/x", "--set", "refine.levels=0",
                                    "--set=fit.joints=[RARM_JOINT0]", "--no-render", "--quick"});
  EXPECT_EQ(cli.command, Command::kRun);
  EXPECT_EQ(cli.target, "experiments/demo.yaml");
  EXPECT_EQ(*cli.out, "/tmp/x");
  ASSERT_EQ(cli.overrides.size(), 2u);
  EXPECT_EQ(cli.overrides[0].key, "refine.levels");
  EXPECT_EQ(cli.overrides[1].value, "[RARM_JOINT0]");
  EXPECT_TRUE(cli.no_render);
  EXPECT_TRUE(cli.quick);
}

TEST(CliArgsTest, RunDefaults) {
  const CliArgs cli = ParseCliArgs({"run", "a.yaml"});
  EXPECT_FALSE(cli.out.has_value());
  EXPECT_TRUE(cli.overrides.empty());
  EXPECT_FALSE(cli.quick);
  EXPECT_FALSE(cli.no_render);
}

TEST(CliArgsTest, RetargetRenderModelInfo) {
  const CliArgs r = ParseCliArgs({"retarget", "clip.bvh", "--out=o", "--trim", "0.05"});
  EXPECT_EQ(r.command, Command::kRetarget);
  EXPECT_EQ(*r.trim_s, 0.05);
  const CliArgs v = ParseCliArgs({"render", "results/demo", "--camera", "side", "--width", "320", "--height", "240"});
  EXPECT_EQ(v.command, Command::kRender);
  EXPECT_EQ(*v.camera, "side");
  EXPECT_EQ(*v.width, 320);
  EXPECT_EQ(*v.height, 240);
  const CliArgs m = ParseCliArgs({"model-info", "models/hrp2_upper.xml"});
  EXPECT_EQ(m.command, Command::kModelInfo);
  EXPECT_EQ(m.target, "models/hrp2_upper.xml");
}

TEST(CliArgsTest, Help) {
  EXPECT_EQ(ParseCliArgs({"--help"}).command, Command::kHelp);
  EXPECT_EQ(ParseCliArgs({"run", "--help"}).help_topic, "run");
  EXPECT_THAT(HelpText(), HasSubstr("odori run EXPERIMENT.yaml"));
  EXPECT_THAT(HelpText(), HasSubstr("2 bad input or config"));
  EXPECT_THAT(HelpText("render"), HasSubstr("RESULTS_DIR"));
}

TEST(CliArgsTest, BadCommandLinesNameTheArgument) {
  using Args = std::vector<std::string>;
  EXPECT_THAT([] { ParseCliArgs(Args{}); }, ThrowsMessage<UsageError>(HasSubstr("missing command")));
  EXPECT_THAT([] { ParseCliArgs(Args{"dance"}); }, ThrowsMessage<UsageError>(HasSubstr("unknown command 'dance'")));
  EXPECT_THAT([] { ParseCliArgs(Args{"run"}); }, ThrowsMessage<UsageError>(HasSubstr("missing EXPERIMENT.yaml")));
  EXPECT_THAT([] { ParseCliArgs(Args{"run", "a.yaml", "--fast"}); },
              ThrowsMessage<UsageError>(HasSubstr("unknown option --fast")));
  EXPECT_THAT([] { ParseCliArgs(Args{"run", "a.yaml", "--out"}); }, ThrowsMessage<UsageError>(HasSubstr("--out needs a value")));
  EXPECT_THAT([] { ParseCliArgs(Args{"run", "a.yaml", "--set", "nokey"}); },
              ThrowsMessage<UsageError>(HasSubstr("--set nokey: must be key=value")));
  EXPECT_THAT([] { ParseCliArgs(Args{"run", "a.yaml", "b.yaml"}); },
              ThrowsMessage<UsageError>(HasSubstr("unexpected argument 'b.yaml'")));
  EXPECT_THAT([] { ParseCliArgs(Args{"retarget", "c.bvh"}); }, ThrowsMessage<UsageError>(HasSubstr("--out DIR is required")));
  EXPECT_THAT([] { ParseCliArgs(Args{"retarget", "c.bvh", "--out", "o", "--trim", "x"}); },
              ThrowsMessage<UsageError>(HasSubstr("--trim x: must be a number")));
  EXPECT_THAT([] { ParseCliArgs(Args{"render", "r", "--width", "99999", "--height", "2"}); },
              ThrowsMessage<UsageError>(HasSubstr("--width 99999: must be an integer in [16, 4096]")));
  EXPECT_THAT([] { ParseCliArgs(Args{"render", "r", "--width", "320"}); },
              ThrowsMessage<UsageError>(HasSubstr("--width and --height go together")));
  EXPECT_THAT([] { ParseCliArgs(Args{"render", "r", "--quick"}); }, ThrowsMessage<UsageError>(HasSubstr("unknown option --quick")));
}

}  // namespace
}  // namespace odori
