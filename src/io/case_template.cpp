// The commented case printed by `colibri template`, generated from the case schema
// (io/case_schema.hpp): every key, with its example value, unit, accepted range, default and
// meaning; alternatives and optional sections commented out. It is a valid case (a test reads
// it back through read_case).
#include <cassert>
#include <string>

#include "io/case_reader.hpp"
#include "io/case_schema.hpp"

namespace colibri {

namespace {

constexpr std::size_t kWidth = 96;         // columns of the template
constexpr std::size_t kCommentColumn = 22;  // where comments start, when the line is shorter

const char* kHeader =
    "# colibri case file: every key, with its default, unit, accepted range and meaning.\n"
    "# SI units throughout; keys ending in _deg are in degrees (converted to radians on input).\n"
    "# Check a case with `colibri check CASE`. Full reference: docs/case_schema.md.\n"
    "# Keys commented out are alternatives or optional sections.\n"
    "#\n"
    "# Section frame S: axis 1 along the blade reference line (span), axis 2 in the rotor plane\n"
    "# towards the leading edge (lag), axis 3 normal to it (flap). Offsets are given as\n"
    "# [lag, flap] = components along axes 2 and 3.\n";

std::string plain(const std::string& markdown) {
  std::string s;
  for (char c : markdown)
    if (c != '`') s += c;
  return s;
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i > 0 ? separator : "") + words[i];
  return s;
}

// "unit, accepted; default: meaning", the comment of a key.
std::string description(const Key& k) {
  std::vector<std::string> parts;
  if (!k.unit.empty()) parts.push_back(k.unit);
  std::string accepted = plain(k.accepted);
  if (accepted.empty()) {
    switch (k.type) {
      case KeyType::kChoice:
      case KeyType::kFlag:
        accepted = join(k.choices, " | ");
        break;
      case KeyType::kNumber:
      case KeyType::kNumbers:
      case KeyType::kNumberList:
      case KeyType::kNumberOrPair:
        accepted = k.range.text().empty() ? "finite" : k.range.text();
        break;
      case KeyType::kInteger:
        accepted = k.max == std::numeric_limits<int>::max()
                       ? "integer >= " + std::to_string(k.min)
                       : "integer " + std::to_string(k.min) + ".." + std::to_string(k.max);
        break;
      default:
        break;
    }
  }
  if (!accepted.empty() && accepted != "see below") parts.push_back(accepted);
  std::string default_phrase;
  if (!k.default_text.empty())  // a value in backticks, or words ("required with ...")
    default_phrase = (k.default_text[0] == '`' ? "default " : "") + plain(k.default_text);
  else if (k.required)
    default_phrase = "required";
  else if (k.has_default)
    default_phrase = "default " + (k.type == KeyType::kNumber || k.type == KeyType::kInteger ||
                                           k.type == KeyType::kNumberOrPair
                                       ? format_number(k.default_number)
                                   : k.default_choice.empty() ? std::string("\"\"")
                                                              : k.default_choice);
  std::string s = join(parts, ", ");
  if (!default_phrase.empty()) s += (s.empty() ? "" : "; ") + default_phrase;
  return s + ": " + plain(k.brief.empty() ? k.meaning : k.brief);
}

// Writes the template, line by line: keys indented as YAML, commented out from column
// `comment_at` (none: < 0), with the comment wrapped to kWidth.
class TemplateWriter {
 public:
  std::string text;

  void section(const Section& s, std::size_t indent, int comment_at, bool list_entry) {
    bool first = true;
    for (const Key& k : s.keys) {
      if (indent == 0) text += "\n";
      const int at = comment_at >= 0 ? comment_at : k.commented ? static_cast<int>(indent) : -1;
      // The first key of a list entry carries the entry's "- ".
      const std::string lead = list_entry && first ? "- " : "";
      const std::size_t key_indent = list_entry && first ? indent - 2 : indent;
      assert(!(list_entry && first && comment_at < 0 && k.commented));
      first = false;
      key(k, key_indent, lead, at);
    }
  }

 private:
  std::string prefix(std::size_t indent, int comment_at) const {
    if (comment_at < 0) return std::string(indent, ' ');
    const std::size_t at = static_cast<std::size_t>(comment_at);
    return std::string(at, ' ') + "# " + std::string(indent - at, ' ');
  }

  void line(const std::string& start, const std::string& comment) {
    std::string l = start;
    const std::size_t column = std::max(l.size() + 2, kCommentColumn);
    std::string rest = comment;
    bool first = true;
    while (!rest.empty()) {
      std::size_t room = kWidth > column + 2 ? kWidth - column - 2 : 20;
      std::size_t cut = rest.size();
      if (cut > room) {
        cut = rest.rfind(' ', room);
        if (cut == std::string::npos || cut == 0) cut = rest.find(' ');
        if (cut == std::string::npos) cut = rest.size();
      }
      if (!first) l = "";
      l += std::string(column - l.size(), ' ') + "# " + rest.substr(0, cut);
      text += l + "\n";
      rest = cut < rest.size() ? rest.substr(cut + 1) : "";
      first = false;
    }
    if (first) text += l + "\n";
  }

  void key(const Key& k, std::size_t indent, const std::string& lead, int comment_at) {
    const std::string start = prefix(indent, comment_at) + lead + k.name + ":";
    const std::size_t inner = indent + lead.size() + 2;
    switch (k.type) {
      case KeyType::kMap:
      case KeyType::kMapOrText:
        line(start, description(k));
        section(schema_section(k.section), inner, comment_at, false);
        return;
      case KeyType::kList:
        line(start, description(k));
        section(schema_section(k.section), inner + 2, comment_at, true);
        for (const std::string& more : k.more_entries)
          text += prefix(inner, comment_at) + more + "\n";
        return;
      case KeyType::kMatrix:
        line(start, description(k));
        for (const std::string& row : k.example_lines)
          text += prefix(inner, comment_at) + row + "\n";
        return;
      default: {
        std::string value = k.example;
        if (value.empty()) value = k.default_choice;
        assert(!value.empty() && "a scalar key has an example or a default");
        line(start + " " + value, description(k));
      }
    }
  }
};

}  // namespace

std::string case_template() {
  TemplateWriter writer;
  writer.text = kHeader;
  writer.section(schema_section("case"), 0, -1, false);
  return writer.text;
}

}  // namespace colibri
