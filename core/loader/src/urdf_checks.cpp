// What a URDF must be before urdfdom reads it (issue 12): text of a bounded size and depth
// with no entity declarations, and one tree of named links and joints. Limits:
// tipover/core/input_limits.hpp, documented in docs/profile-format.md.
#include <tinyxml.h>

#include <map>
#include <set>
#include <string_view>

#include "loader_internal.hpp"
#include "tipover/core/input_limits.hpp"

namespace tipover::detail {
namespace {

std::string lineOf(const std::string& text, std::size_t byte) {
  const auto lines = std::count(text.begin(), text.begin() + static_cast<long>(byte), '\n');
  return "line " + std::to_string(lines + 1);
}

// The offset just past the first `end` at or after `from` (the text's size when absent).
std::size_t pastNext(const std::string& text, std::size_t from, std::string_view end) {
  const std::size_t at = text.find(end, from);
  return at == std::string::npos ? text.size() : at + end.size();
}

// The offset of the '>' closing the tag that starts at `from`, quoted values skipped.
std::size_t tagEnd(const std::string& text, std::size_t from) {
  char quote = 0;
  for (std::size_t i = from; i < text.size(); ++i) {
    if (quote != 0) {
      if (text[i] == quote) quote = 0;
    } else if (text[i] == '"' || text[i] == '\'') {
      quote = text[i];
    } else if (text[i] == '>') {
      return i;
    }
  }
  return text.size();
}

std::string elementAt(const TiXmlElement& element, const char* tag) {
  return std::string("<") + tag + "> at line " + std::to_string(element.Row());
}

// Every <link> and <joint> named once; returns the joints' names by their child link.
std::map<std::string, std::string> parentJoints(const TiXmlElement& robot, const std::string& file,
                                                std::set<std::string>& links) {
  std::set<std::string> joints;
  std::map<std::string, std::string> parentOf;
  for (const char* tag : {"link", "joint"}) {
    std::set<std::string>& names = std::string_view(tag) == "link" ? links : joints;
    for (const TiXmlElement* e = robot.FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
      const char* name = e->Attribute("name");
      if (name == nullptr || *name == '\0')
        throw ModelError(ErrorKind::Structure, file, elementAt(*e, tag), "has no name");
      if (!names.insert(name).second)
        throw ModelError(ErrorKind::Structure, file, std::string(tag) + " '" + name + "'",
                         "is defined twice (" + elementAt(*e, tag) + ")");
      const TiXmlElement* child =
          std::string_view(tag) == "joint" ? e->FirstChildElement("child") : nullptr;
      const char* childLink = child ? child->Attribute("link") : nullptr;
      if (childLink == nullptr) continue;  // urdfdom names what is missing
      if (const auto [it, added] = parentOf.emplace(childLink, name); !added) {
        throw ModelError(ErrorKind::Structure, file, std::string("link '") + childLink + "'",
                         "has two parent joints ('" + it->second + "' and '" + name +
                             "'): a closed loop, which a robot tree cannot have");
      }
    }
  }
  return parentOf;
}

}  // namespace

void checkUrdfText(const std::string& text, const std::string& file) {
  if (const auto nul = limits::nulByte(text))
    throw ModelError(ErrorKind::Syntax, file, "byte " + std::to_string(*nul),
                     "a NUL byte: not a text file");
  if (text.size() > limits::kUrdfBytes)
    throw ModelError(ErrorKind::OutOfRange, file, "",
                     std::to_string(text.size()) + " bytes; a URDF may have at most " +
                         std::to_string(limits::kUrdfBytes >> 20) + " MiB");
  int depth = 0;
  for (std::size_t i = text.find('<'); i < text.size(); i = text.find('<', i)) {
    const std::string_view rest = std::string_view(text).substr(i);
    if (rest.starts_with("<!--")) {
      i = pastNext(text, i, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      i = pastNext(text, i, "]]>");
    } else if (rest.starts_with("<!")) {
      throw ModelError(ErrorKind::Syntax, file, lineOf(text, i),
                       "a document type or entity declaration (<!DOCTYPE>, <!ENTITY>): XML "
                       "entities are not accepted in a URDF");
    } else if (rest.starts_with("<?")) {
      i = pastNext(text, i, "?>");
    } else {
      const std::size_t end = tagEnd(text, i);
      const bool selfClosing = end < text.size() && text[end - 1] == '/';
      if (rest.starts_with("</"))
        --depth;
      else if (!selfClosing && ++depth > limits::kUrdfDepth)
        throw ModelError(
            ErrorKind::Syntax, file, lineOf(text, i),
            "elements nested more than " + std::to_string(limits::kUrdfDepth) + " deep");
      i = end;
    }
  }
}

void checkUrdfTree(const TiXmlElement& robot, const std::string& file) {
  std::set<std::string> links;
  const std::map<std::string, std::string> parentOf = parentJoints(robot, file, links);
  std::string roots;
  int rootCount = 0;
  for (const std::string& link : links) {
    if (parentOf.count(link) != 0) continue;
    roots += (rootCount++ == 0 ? "'" : ", '") + link + "'";
  }
  if (rootCount > 1)
    throw ModelError(ErrorKind::Structure, file, "<robot>",
                     std::to_string(rootCount) + " links without a parent joint (" + roots +
                         "): a robot is one tree with one root");
}

void checkWithin(const std::string& file, const std::string& element, const std::string& what,
                 std::initializer_list<double> values, double low, double high) {
  for (double value : values) {
    if (const std::string problem = limits::rangeProblem(value, low, high); !problem.empty())
      throw ModelError(ErrorKind::OutOfRange, file, element, what + " " + problem);
  }
}

}  // namespace tipover::detail
