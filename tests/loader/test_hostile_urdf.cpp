// Hostile URDFs (issue 12): each is the small test robot with one thing broken, and each is
// refused with one line naming the file, the element and the value, never loaded with a
// number silently dropped, never a crash.
#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <string>
#include <vector>

#include "loader_test_support.hpp"

namespace tipover::loader_test {
namespace {

std::string smallWmmText() {
  std::ifstream in(smallWmm(), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The small robot with the first `from` replaced by `to` (which must be there).
std::string withReplaced(const std::string& from, const std::string& to) {
  std::string text = smallWmmText();
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test input lacks " + from);
  return text.replace(at, from.size(), to);
}

// The small robot with `extra` added as the first children of <robot>.
std::string withAdded(const std::string& extra) {
  return withReplaced("<robot name=\"small_wmm\">", "<robot name=\"small_wmm\">" + extra);
}

struct HostileUrdf {
  std::string name;
  ErrorKind kind;
  std::string text;
  std::vector<std::string> parts;  // expected in what()
};

void PrintTo(const HostileUrdf& input, std::ostream* out) { *out << input.name; }

class HostileUrdfs : public ::testing::TestWithParam<HostileUrdf> {};

TEST_P(HostileUrdfs, AreRefusedNamingTheFileAndTheElement) {
  const HostileUrdf& input = GetParam();
  TemporaryFolder folder;
  const std::string path = folder.write("robot.urdf", input.text);
  try {
    (void)load(path);
    FAIL() << "loaded without an error";
  } catch (const ModelError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    for (const std::string& part : input.parts)
      EXPECT_TRUE(contains(message, part)) << message << "\n  lacks: " << part;
    EXPECT_EQ(e.kind(), input.kind) << message << "\n  kind: " << toString(e.kind());
  }
}

const std::string kBaseMass = "<mass value=\"20\"/>";
const std::string kWheelRadius = "<cylinder radius=\"0.1\" length=\"0.05\"/>";
const std::string kWheelJoint = "<joint name=\"front_left_wheel_joint\" type=\"continuous\">";

std::string allMassesZero() {
  return std::regex_replace(smallWmmText(), std::regex("<mass value=\"[^\"]*\"/>"),
                            "<mass value=\"0\"/>");
}

INSTANTIATE_TEST_SUITE_P(
    Loader, HostileUrdfs,
    ::testing::Values(
        HostileUrdf{"InfiniteMass",
                    ErrorKind::Syntax,
                    withReplaced(kBaseMass, "<mass value=\"inf\"/>"),
                    {"base_link"}},
        HostileUrdf{"NanMass",
                    ErrorKind::Syntax,
                    withReplaced(kBaseMass, "<mass value=\"nan\"/>"),
                    {"base_link"}},
        HostileUrdf{"HugeMass",
                    ErrorKind::OutOfRange,
                    withReplaced(kBaseMass, "<mass value=\"1e300\"/>"),
                    {"link 'base_link'", "mass", "1e+300"}},
        HostileUrdf{"HugeInertia",
                    ErrorKind::OutOfRange,
                    withReplaced("ixx=\"0.3\"", "ixx=\"1e30\""),
                    {"link 'base_link'", "inertia", "1e+30"}},
        HostileUrdf{"HugeOrigin",
                    ErrorKind::OutOfRange,
                    withReplaced("<origin xyz=\"0.2 0.25 -0.05\"/>", "<origin xyz=\"1e30 0 0\"/>"),
                    {"joint 'front_left_wheel_joint'", "<origin>", "1e+30"}},
        HostileUrdf{"HugeBox",
                    ErrorKind::OutOfRange,
                    withReplaced("<box size=\"0.6 0.4 0.2\"/>", "<box size=\"1e30 0.4 0.2\"/>"),
                    {"link 'base_link'", "size", "1e+30"}},
        HostileUrdf{"NegativeWheelRadius",
                    ErrorKind::OutOfRange,
                    withReplaced(kWheelRadius, "<cylinder radius=\"-0.1\" length=\"0.05\"/>"),
                    {"link 'front_left_wheel'", "radius", "-0.1"}},
        HostileUrdf{"ZeroWheelRadius",
                    ErrorKind::OutOfRange,
                    withReplaced(kWheelRadius, "<cylinder radius=\"0\" length=\"0.05\"/>"),
                    {"link 'front_left_wheel'", "radius"}},
        HostileUrdf{"HugeEffort",
                    ErrorKind::OutOfRange,
                    withReplaced("effort=\"", "effort=\"1e30"),
                    {"joint '", "effort", "1e+30"}},
        HostileUrdf{"ZeroTotalMass", ErrorKind::OutOfRange, allMassesZero(), {"total mass"}},
        HostileUrdf{
            "LinkWithoutName", ErrorKind::Structure, withAdded("<link/>"), {"<link>", "no name"}},
        HostileUrdf{"JointWithoutName",
                    ErrorKind::Structure,
                    withAdded("<joint type=\"fixed\"><parent link=\"base_link\"/>"
                              "<child link=\"extra\"/></joint><link name=\"extra\"/>"),
                    {"<joint>", "no name"}},
        HostileUrdf{"DuplicateLinkName",
                    ErrorKind::Structure,
                    withAdded("<link name=\"base_link\"/>"),
                    {"link 'base_link'", "twice"}},
        HostileUrdf{
            "ClosedLoop",
            ErrorKind::Structure,
            withAdded("<joint name=\"loop\" type=\"fixed\"><parent link=\"rear_left_wheel\"/>"
                      "<child link=\"front_left_wheel\"/></joint>"),
            {"link 'front_left_wheel'", "two parent joints", "loop"}},
        HostileUrdf{"EntityBomb",
                    ErrorKind::Syntax,
                    "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY a \"aaaaaaaaaa\">"
                    "<!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">]>\n" +
                        withReplaced("<?xml version=\"1.0\"?>", ""),
                    {"line 2", "entity"}},
        HostileUrdf{
            "PackageEscape",
            ErrorKind::OutOfRange,
            withReplaced(kWheelRadius, "<mesh filename=\"package://small/../../../etc/passwd\"/>"),
            {"link 'front_left_wheel'", "package://small/../../../etc/passwd", "outside"}}));

// Nested elements: refused quickly past the documented depth, never a stack overflow.
std::string nested(int depth) {
  std::string text = "<robot name=\"deep\">";
  for (int i = 0; i < depth; ++i) text += "<a>";
  for (int i = 0; i < depth; ++i) text += "</a>";
  return text + "</robot>";
}

TEST(HostileUrdfDepth, DeepNestingIsRefusedQuickly) {
  TemporaryFolder folder;
  for (const int depth : {20'000, 50'000}) {
    const std::string path = folder.write("deep.urdf", nested(depth));
    const auto start = std::chrono::steady_clock::now();
    try {
      (void)load(path);
      ADD_FAILURE() << depth << " deep: loaded without an error";
    } catch (const ModelError& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Syntax) << e.what();
      EXPECT_TRUE(contains(e.what(), "nested")) << e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 0.5) << depth << " deep";
  }
}

TEST(HostileUrdfText, NulByteIsRefused) {
  TemporaryFolder folder;
  std::string text = smallWmmText();
  text.insert(text.find("<robot"), std::string(1, '\0'));
  const std::string path = folder.write("nul.urdf", text);
  try {
    (void)load(path);
    FAIL() << "loaded without an error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Syntax) << e.what();
    EXPECT_TRUE(contains(e.what(), "NUL")) << e.what();
  }
}

}  // namespace
}  // namespace tipover::loader_test
