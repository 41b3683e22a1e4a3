// OptionRow tables: the declaration binds each row to its member, and the
// check refuses what a row does not take, naming the option.
#include <gtest/gtest.h>

#include <array>

#include "options/engine_options.hpp"
#include "options/option_table.hpp"

namespace po = boost::program_options;

namespace dem::options {
namespace {

struct Toy {
  std::string mode = "a";
  int count = 2;
  double size = 0.0;
  bool flag = false;
  std::vector<std::string> words;
};
constexpr const char* modes[] = {"a", "b"};
bool in_b(const Toy& t) { return t.mode == "b"; }
const std::array<OptionRow<Toy>, 5> toy_rows{{
    {"mode", &Toy::mode, "a | b", true, any_number, modes},
    {"count", &Toy::count, "at least 1", true, at_least(1.0)},
    {"size", &Toy::size, "mode b: positive, unset unless given", false, positive, {}, in_b, "--mode b"},
    {"flag", &Toy::flag, "mode b: a flag", true, any_number, {}, in_b, "--mode b"},
    {"words", &Toy::words, "repeatable"},
}};

/// `args` read into a Toy and checked; the refusal's text, or "" when taken.
std::string refusal(std::vector<std::string> args, Toy* out = nullptr) {
  Toy t;
  po::options_description opts;
  add_option_rows<Toy>(opts, toy_rows, t);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(opts).run(), vm);
  po::notify(vm);
  try {
    check_option_rows<Toy>(vm, toy_rows, t);
  } catch (const InputError& e) {
    return e.what();
  }
  if (out) *out = t;
  return "";
}

TEST(OptionTable, BindsEveryKindOfMember) {
  Toy t;
  ASSERT_EQ(refusal({"--mode", "b", "--count", "3", "--size", "0.5", "--flag", "--words", "x", "--words", "y"}, &t), "");
  EXPECT_EQ(t.mode, "b");
  EXPECT_EQ(t.count, 3);
  EXPECT_EQ(t.size, 0.5);
  EXPECT_TRUE(t.flag);
  EXPECT_EQ(t.words, (std::vector<std::string>{"x", "y"}));
  ASSERT_EQ(refusal({}, &t), "");  // the defaults are taken, the unset number not checked
  EXPECT_EQ(t.mode, "a");
  EXPECT_EQ(t.count, 2);
  EXPECT_FALSE(t.flag);
}

TEST(OptionTable, RefusesWhatARowDoesNotTake) {
  EXPECT_EQ(refusal({"--mode", "c"}), "--mode: expected a | b, got 'c'");
  EXPECT_EQ(refusal({"--count", "0"}), "--count must be at least 1, got 0");
  EXPECT_EQ(refusal({"--mode", "b", "--size", "0"}), "--size must be positive, got 0");
  EXPECT_EQ(refusal({"--size", "1"}), "--size is for --mode b");
  EXPECT_EQ(refusal({"--flag"}), "--flag is for --mode b");
}

TEST(EngineOptions, EachLammpsOptionIsRefusedForThisEngine) {
  for (const OptionRow<EngineOptions>& row : engine_option_rows()) {
    if (std::string(row.option) == "engine") continue;
    EXPECT_TRUE(row.applies && !row.applies(EngineOptions{})) << row.option;
    EXPECT_STREQ(row.applies_text, "--engine lammps") << row.option;
  }
}

}  // namespace
}  // namespace dem::options
