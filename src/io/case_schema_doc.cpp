// The key tables of docs/case_schema.md, generated from the case schema (case_schema.cpp).
// The doc's prose is hand-written; only the blocks between the schema markers are generated,
// and a test (tests/unit_case_schema.cpp) fails when the checked-in doc differs.
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/case_schema.hpp"
#include "spec/sweep_parameter.hpp"

namespace colibri {

namespace {

const std::string kBegin = "<!-- schema: ";
const std::string kBeginEnd = " -->";
const std::string kEnd = "<!-- end schema -->";
// The block of the parameters a parameter sweep can vary (spec/sweep_parameter.cpp's table).
const std::string kSweepParameters = "sweep.parameter";

std::string quoted(const std::string& word) { return "`" + word + "`"; }

std::string join_quoted(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) s += (i > 0 ? ", " : "") + quoted(words[i]);
  return s;
}

std::string type_text(const Key& k) {
  switch (k.type) {
    case KeyType::kText:
      return "text";
    case KeyType::kChoice:
      return "text";
    case KeyType::kFlag:
      return "`true` or `false`";
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kNumbers:
      return std::to_string(k.size) + " numbers";
    case KeyType::kNumberList:
      return "list of numbers";
    case KeyType::kNumberOrPair:
      return "number or `[x, y]`";
    case KeyType::kMatrix:
      return "6 lists of 6 numbers";
    case KeyType::kMap:
      return "map";
    case KeyType::kMapOrText:
      return "map or text";
    case KeyType::kList:
      return "list of maps";
  }
  return "";
}

std::string default_text(const Key& k) {
  if (!k.default_text.empty()) return k.default_text;
  if (k.required) return "required";
  if (!k.has_default) return "";
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
    case KeyType::kNumberOrPair:
      return format_number(k.default_number);
    case KeyType::kText:
      return quoted("\"" + k.default_choice + "\"");
    default:
      return quoted(k.default_choice);
  }
}

std::string accepted_text(const Key& k) {
  if (!k.accepted.empty()) return k.accepted;
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kNumbers:
    case KeyType::kNumberOrPair:
    case KeyType::kNumberList:
    case KeyType::kMatrix: {
      const std::string range = k.range.text();
      return range.empty() ? "finite" : range;
    }
    case KeyType::kInteger:
      if (k.max == std::numeric_limits<int>::max()) return ">= " + std::to_string(k.min);
      return std::to_string(k.min) + ".." + std::to_string(k.max);
    case KeyType::kChoice:
    case KeyType::kFlag:
      return join_quoted(k.choices);
    case KeyType::kText:
      return "any";
    default:
      return "";
  }
}

// Markdown table cells may not hold a '|'.
std::string cell(const std::string& text) {
  std::string s;
  for (char c : text) s += c == '|' ? std::string("\\|") : std::string(1, c);
  return s;
}

// The parameters of a parameter sweep, from their own table (spec/sweep_parameter.cpp).
std::string sweep_parameter_table() {
  std::ostringstream out;
  out << "| `parameter` | unit | range | needs | meaning |\n";
  out << "| --- | --- | --- | --- | --- |\n";
  for (const SweepParameter& p : sweep_parameters()) {
    const Range range{p.min, p.max, p.min_open, false};
    out << "| " << quoted(p.name) << " | " << p.unit << " | " << cell(range.text()) << " | "
        << cell(p.needs) << " | " << cell(p.meaning) << " |\n";
  }
  return out.str();
}

// The generated text of a block: a section's key table, or the sweep parameters; "" if the
// name is neither.
std::string block_text(const std::string& name) {
  if (name == kSweepParameters) return sweep_parameter_table();
  for (const Section& s : case_schema())
    if (s.name == name) return schema_table(s);
  return "";
}

// Every block a doc must have: the sections, then the sweep parameters.
std::vector<std::string> block_names() {
  std::vector<std::string> names;
  for (const Section& s : case_schema()) names.push_back(s.name);
  names.push_back(kSweepParameters);
  return names;
}

}  // namespace

std::string schema_table(const Section& section) {
  std::ostringstream out;
  out << "| key | type | default | unit | accepted | meaning |\n";
  out << "| --- | --- | --- | --- | --- | --- |\n";
  for (const Key& k : section.keys) {
    out << "| " << quoted(k.name) << " | " << cell(type_text(k)) << " | "
        << cell(default_text(k)) << " | " << cell(k.unit) << " | " << cell(accepted_text(k))
        << " | " << cell(k.meaning) << " |\n";
  }
  return out.str();
}

std::string schema_tables() {
  std::string s;
  for (const std::string& name : block_names())
    s += kBegin + name + kBeginEnd + "\n" + block_text(name) + kEnd + "\n\n";
  return s;
}

std::string regenerate_schema_doc(const std::string& doc) {
  std::istringstream in(doc);
  std::string out;
  std::string line;
  std::set<std::string> seen;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    out += line + "\n";
    if (line.rfind(kBegin, 0) != 0) continue;
    const std::size_t end = line.rfind(kBeginEnd);
    if (end == std::string::npos || end < kBegin.size())
      throw std::runtime_error("line " + std::to_string(number) + ": expected '" + kBegin +
                               "NAME" + kBeginEnd + "'");
    const std::string name = line.substr(kBegin.size(), end - kBegin.size());
    const std::string text = block_text(name);
    if (text.empty())
      throw std::runtime_error("line " + std::to_string(number) + ": no schema section '" +
                               name + "'");
    if (!seen.insert(name).second)
      throw std::runtime_error("line " + std::to_string(number) + ": section '" + name +
                               "' given twice");
    bool closed = false;
    while (std::getline(in, line)) {
      ++number;
      if (line == kEnd) {
        closed = true;
        break;
      }
    }
    if (!closed)
      throw std::runtime_error("section '" + name + "': no '" + kEnd + "' line after it");
    out += text + kEnd + "\n";
  }
  for (const std::string& name : block_names())
    if (!seen.count(name))
      throw std::runtime_error("no table for '" + name + "' (expected a line '" + kBegin + name +
                               kBeginEnd + "')");
  return out;
}

}  // namespace colibri
