// The definitions table behind the tooltips: every term has a symbol, a meaning and a source,
// and every equation number it cites is one the paper (../shared/paper) numbers "(N)", so a
// tooltip never points at an equation the paper does not have.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tipover/app/definitions.hpp"

namespace tipover {
namespace {

constexpr int kTermCount = static_cast<int>(Term::Count);

TEST(Definitions, EveryTermHasASymbolAMeaningAndASource) {
  for (int k = 0; k < kTermCount; ++k) {
    const Definition& d = definition(static_cast<Term>(k));
    EXPECT_FALSE(d.symbol.empty()) << "term " << k;
    EXPECT_GT(d.meaning.size(), 20U) << "term " << k;
    EXPECT_FALSE(d.equation.empty()) << "term " << k;
    const std::string text = definitionText(static_cast<Term>(k));
    EXPECT_NE(text.find(d.meaning), std::string::npos);
    EXPECT_NE(text.find(d.equation), std::string::npos);
  }
}

TEST(Definitions, SymbolsAreDistinct) {
  for (int a = 0; a < kTermCount; ++a)
    for (int b = a + 1; b < kTermCount; ++b)
      EXPECT_NE(definition(static_cast<Term>(a)).symbol, definition(static_cast<Term>(b)).symbol);
}

TEST(Definitions, EveryCitedEquationIsNumberedInThePaper) {
  const std::filesystem::path paper =
      std::filesystem::path(TIPOVER_SHARED_MODELS_DIR) / ".." / "paper" / "ding-2019-itomsc.md";
  if (!std::filesystem::exists(paper)) GTEST_SKIP() << "the paper's text is absent: " << paper;
  std::ifstream in(paper);
  std::stringstream text;
  text << in.rdbuf();
  const std::string body = text.str();
  // "Eq. 26", "Eqs. 30–31", "Eqs. 33, 25": every number after "Eq".
  const std::regex cite(R"(Eqs?\. ([0-9–, ]+))");
  const std::regex number("[0-9]+");
  int cited = 0;
  for (int k = 0; k < kTermCount; ++k) {
    const std::string source(definition(static_cast<Term>(k)).equation);
    for (std::sregex_iterator c(source.begin(), source.end(), cite), end; c != end; ++c) {
      const std::string numbers = (*c)[1];
      for (std::sregex_iterator n(numbers.begin(), numbers.end(), number); n != end; ++n) {
        EXPECT_NE(body.find("\\quad (" + n->str() + ")"), std::string::npos)
            << "term " << k << " cites Eq. " << n->str();
        ++cited;
      }
    }
  }
  EXPECT_GT(cited, 20);
}

}  // namespace
}  // namespace tipover
