#include "aero/c81.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string_view>

#include "spec/input_error.hpp"

namespace colibri {

namespace {

constexpr int kField = 7;      // columns of a number field
constexpr int kPerLine = 9;    // values on a line after its first field
constexpr int kTitle = 30;     // columns of the title
constexpr int kMinAngles = 5;  // gsl_interp_akima_periodic's minimum size
// Values at -180 and +180 deg may differ by this much relative to the column's largest
// magnitude (at least 1): rounding, not a discontinuity.
constexpr double kPeriodicTolerance = 1e-9;

const char* const kBlockName[3] = {"lift (CL)", "drag (CD)", "moment (CM)"};
const char* const kCountName[6] = {"ML", "NL", "MD", "ND", "MM", "NM"};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// True if text[from, to) holds only blanks (positions past the end count as blank).
bool all_blank(std::string_view text, size_t from, size_t to) {
  for (size_t i = from; i < std::min(to, text.size()); ++i)
    if (!is_blank(text[i])) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && is_blank(s[b])) ++b;
  while (e > b && is_blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

// The shortest decimal text that reads back as `v` (for messages and the wide variant).
std::string shortest(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A whole token as a finite double: std::from_chars, plus a leading '+' and a Fortran 'D'
// exponent.
bool to_double(std::string_view token, double* value) {
  std::string t(token);
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.erase(0, 1);
  for (char& c : t)
    if (c == 'D' || c == 'd') c = 'e';
  if (t.empty()) return false;
  const char* end = t.data() + t.size();
  const std::from_chars_result r = std::from_chars(t.data(), end, *value);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(*value);
}

bool to_int(std::string_view token, int* value) {
  token = trim(token);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const std::from_chars_result r = std::from_chars(token.data(), end, *value);
  return r.ec == std::errc() && r.ptr == end;
}

// Non-blank lines of the input with their 1-based numbers.
class Lines {
 public:
  Lines(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  bool next(std::string* text) {
    while (std::getline(in_, *text)) {
      ++number_;
      if (!text->empty() && text->back() == '\r') text->pop_back();
      if (!all_blank(*text, 0, text->size())) return true;
    }
    return false;
  }
  // The line last returned.
  std::string where() const { return name_ + ":" + std::to_string(number_); }
  // After the end of the file: the line after the last one.
  std::string where_end() const { return name_ + ":" + std::to_string(number_ + 1); }
  int number() const { return number_; }

 private:
  std::istream& in_;
  const std::string& name_;
  int number_ = 0;
};

struct Position {
  int line = 0;
  int column = 0;
};

// Where each number of a block was read: mach[j]; rows[i][0] the angle, rows[i][1 + j] the
// value for Mach number j.
struct BlockPositions {
  std::vector<Position> mach;
  std::vector<std::vector<Position>> rows;
};

// Maps a number of a block to "source:line" and a "column N: " prefix; without positions
// (data built in code) to the source alone.
class Locator {
 public:
  Locator(const std::string& source, const BlockPositions* positions)
      : source_(source), positions_(positions) {}
  // row < 0: Mach number `index`; else index 0 is the angle, 1 + j the value for Mach j.
  std::string where(int row, size_t index) const {
    if (!positions_) return source_;
    return source_ + ":" + std::to_string(at(row, index).line);
  }
  std::string column(int row, size_t index) const {
    if (!positions_) return std::string();
    return "column " + std::to_string(at(row, index).column) + ": ";
  }

 private:
  const Position& at(int row, size_t index) const {
    return row < 0 ? positions_->mach[index] : positions_->rows[static_cast<size_t>(row)][index];
  }
  const std::string& source_;
  const BlockPositions* positions_;
};

// The checks of validate_c81 on one block (see c81.hpp), in the order of the file.
void check_block(const C81Block& b, int block, const Locator& loc) {
  const std::string name = std::string("the ") + kBlockName[block] + " block";
  const size_t nm = b.mach.size();
  const size_t na = b.alpha_deg.size();
  if (nm == 0) throw InputError(loc.where(-1, 0), "", name + " has no Mach numbers");
  if (b.values.size() != na)
    throw InputError(loc.where(-1, 0), "",
                     name + " has " + std::to_string(na) + " angles of attack but " +
                         std::to_string(b.values.size()) + " rows of values");
  for (size_t i = 0; i < na; ++i)
    if (b.values[i].size() != nm)
      throw InputError(loc.where(-1, 0), "",
                       name + ": row " + std::to_string(i + 1) + " has " +
                           std::to_string(b.values[i].size()) + " values for " +
                           std::to_string(nm) + " Mach numbers");
  for (size_t j = 0; j < nm; ++j) {
    const double m = b.mach[j];
    if (!std::isfinite(m) || m < 0)
      throw InputError(loc.where(-1, j), "",
                       loc.column(-1, j) + "Mach number " + std::to_string(j + 1) + " of " + name +
                           " is " + shortest(m) + "; expected a Mach number >= 0");
    if (j > 0 && !(m > b.mach[j - 1]))
      throw InputError(loc.where(-1, j), "",
                       loc.column(-1, j) + "Mach number " + std::to_string(j + 1) + " of " + name +
                           " (" + shortest(m) + ") is not above the one before it (" +
                           shortest(b.mach[j - 1]) +
                           "); expected strictly increasing Mach numbers");
  }
  if (na == 0) throw InputError(loc.where(-1, 0), "", name + " has no angles of attack");
  const std::string cover = " (the table must cover -180..180 deg, for reverse flow)";
  if (b.alpha_deg.front() != -180.0)
    throw InputError(loc.where(0, 0), "",
                     loc.column(0, 0) + name + " starts at " + shortest(b.alpha_deg.front()) +
                         " deg; expected -180 deg" + cover);
  for (size_t i = 1; i < na; ++i) {
    const double a = b.alpha_deg[i];
    if (!std::isfinite(a) || !(a > b.alpha_deg[i - 1]))
      throw InputError(loc.where(static_cast<int>(i), 0), "",
                       loc.column(static_cast<int>(i), 0) + "angle " + shortest(a) + " deg (row " +
                           std::to_string(i + 1) + " of " + name +
                           ") is not above the angle before it (" + shortest(b.alpha_deg[i - 1]) +
                           " deg); expected strictly increasing angles of attack");
  }
  const int last = static_cast<int>(na) - 1;
  if (b.alpha_deg.back() != 180.0)
    throw InputError(loc.where(last, 0), "",
                     loc.column(last, 0) + name + " ends at " + shortest(b.alpha_deg.back()) +
                         " deg; expected 180 deg" + cover);
  if (na < static_cast<size_t>(kMinAngles))
    throw InputError(loc.where(last, 0), "",
                     loc.column(last, 0) + name + " has " + std::to_string(na) +
                         " angles of attack; expected at least " + std::to_string(kMinAngles) +
                         " (the periodic Akima spline needs them)");
  for (size_t i = 0; i < na; ++i)
    for (size_t j = 0; j < nm; ++j)
      if (!std::isfinite(b.values[i][j]))
        throw InputError(loc.where(static_cast<int>(i), 1 + j), "",
                         loc.column(static_cast<int>(i), 1 + j) + "the value of " + name + " at " +
                             shortest(b.alpha_deg[i]) + " deg, Mach " + shortest(b.mach[j]) +
                             " is not a finite number");
  for (size_t j = 0; j < nm; ++j) {
    // Equal up to rounding: a table computed in code (sin(2 alpha) at +-pi) differs by ulps.
    double scale = 1.0;
    for (size_t i = 0; i < na; ++i) scale = std::max(scale, std::abs(b.values[i][j]));
    if (std::abs(b.values.back()[j] - b.values.front()[j]) > kPeriodicTolerance * scale)
      throw InputError(loc.where(last, 1 + j), "",
                       loc.column(last, 1 + j) + "the value of " + name + " at 180 deg, Mach " +
                           shortest(b.mach[j]) + " (" + shortest(b.values.back()[j]) +
                           ") differs from the one at -180 deg (" + shortest(b.values.front()[j]) +
                           "); expected equal values (the table is periodic in angle of attack)");
  }
}

// What one line of a block must hold, for reading it and for the messages.
struct LineSpec {
  enum Kind { kMach, kRow, kContinuation } kind;
  int block;   // 0 lift, 1 drag, 2 moment
  int row;     // angle row (kRow, kContinuation)
  int first;   // index of the line's first Mach number / value
  int count;   // Mach numbers or values on the line (the angle not included)
  int nm, na;  // the block's counts from the header
  bool leading_blank() const { return kind != kRow; }
  int numbers() const { return count + (kind == kRow ? 1 : 0); }

  std::string counts() const {
    return std::string(kCountName[2 * block]) + " = " + std::to_string(nm) + ", " +
           kCountName[2 * block + 1] + " = " + std::to_string(na) + " in the header";
  }
  std::string range(const char* what) const {
    return std::string(what) + (count == 1 ? " " : "s ") + std::to_string(first + 1) +
           (count == 1 ? std::string() : "-" + std::to_string(first + count));
  }
  std::string block_name() const { return std::string("the ") + kBlockName[block] + " block"; }
  // All the line holds.
  std::string summary() const {
    switch (kind) {
      case kMach:
        return range("Mach number") + " of " + block_name() + "; " + counts();
      case kRow:
        return "the angle of row " + std::to_string(row + 1) + " of " + block_name() +
               ", then its values for " + range("Mach number") + "; " + counts();
      default:
        return "the values for " + range("Mach number") + " of row " + std::to_string(row + 1) +
               " of " + block_name() + " (a continuation line); " + counts();
    }
  }
  // Number k of the line.
  std::string number(int k) const {
    if (kind == kRow && k == 0)
      return "the angle of attack (deg) of row " + std::to_string(row + 1) + " of " + block_name();
    const int j = first + k - (kind == kRow ? 1 : 0);
    if (kind == kMach) return "Mach number " + std::to_string(j + 1) + " of " + block_name();
    return "the value for Mach number " + std::to_string(j + 1) + " in row " +
           std::to_string(row + 1) + " of " + block_name();
  }
};

struct Number {
  double value;
  int column;  // 1-based, first character
};

std::string found(std::string_view rest) {
  rest = trim(rest);
  return rest.empty() ? std::string("the end of the line") : "'" + std::string(rest) + "'";
}

// Reads the numbers of one line as fixed fields; returns an empty string or the error, and
// in `progress` how many fields were read before it.
std::string read_fixed(const std::string& text, const LineSpec& spec, std::vector<Number>* out,
                       int* progress) {
  out->clear();
  *progress = 0;
  size_t start = 0;
  if (spec.leading_blank()) {
    if (!all_blank(text, 0, kField)) {
      size_t c = 0;
      while (is_blank(text[c])) ++c;
      return "column " + std::to_string(c + 1) + ": expected " + std::to_string(kField) +
             " blank columns, then " + spec.summary() + "; found " +
             found(std::string_view(text).substr(c));
    }
    start = kField;
  }
  for (int k = 0; k < spec.numbers(); ++k, start += kField) {
    const std::string_view field =
        start < text.size() ? std::string_view(text).substr(start, kField) : std::string_view();
    const std::string_view value = trim(field);
    const std::string columns =
        "columns " + std::to_string(start + 1) + "-" + std::to_string(start + kField);
    if (value.empty())
      return "column " + std::to_string(start + 1) + ": expected " + spec.number(k) + " in " +
             columns + ", found " + (start < text.size() ? "blanks" : "the end of the line") +
             " (" + spec.summary() + ")";
    const int column = static_cast<int>(start + (value.data() - field.data())) + 1;
    double v = 0;
    if (!to_double(value, &v))
      return "column " + std::to_string(column) + ": '" + std::string(value) +
             "' is not a number; expected " + spec.number(k) + " in " + columns;
    out->push_back({v, column});
    *progress = k + 1;
  }
  if (!all_blank(text, start, text.size())) {
    size_t c = start;
    while (is_blank(text[c])) ++c;
    return "column " + std::to_string(c + 1) + ": unexpected " +
           found(std::string_view(text).substr(c)) + " after " + spec.summary();
  }
  return std::string();
}

// Reads the numbers of one line, whitespace-separated or else in fixed fields (c81.hpp).
// When neither works, the message is the one of the reading that got further; the fixed
// one if every token sits inside one 7-column field (a fixed line with a blank field).
std::vector<Number> read_numbers(const std::string& text, const LineSpec& spec,
                                 const std::string& where) {
  std::vector<Number> tokens;
  std::string token_error;
  int token_progress = -1;  // tokens read before the first bad one
  bool fixed_like = true;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_blank(text[i])) ++i;
    if (i == text.size()) break;
    const size_t b = i;
    while (i < text.size() && !is_blank(text[i])) ++i;
    fixed_like = fixed_like && b / kField == (i - 1) / kField;
    double v = 0;
    const std::string_view token = std::string_view(text).substr(b, i - b);
    if (!to_double(token, &v) && token_progress < 0) {
      const int k = static_cast<int>(tokens.size());
      token_progress = k;
      token_error = "column " + std::to_string(b + 1) + ": '" + std::string(token) +
                    "' is not a number; expected " +
                    (k < spec.numbers() ? spec.number(k) : spec.summary());
    }
    tokens.push_back({v, static_cast<int>(b) + 1});
  }
  const int n = static_cast<int>(tokens.size());
  if (n == spec.numbers()) {
    if (token_progress < 0) return tokens;
    throw InputError(where, "", token_error);
  }
  std::vector<Number> fields;
  int fixed_progress = 0;
  const std::string fixed_error = read_fixed(text, spec, &fields, &fixed_progress);
  if (fixed_error.empty()) return fields;
  if (fixed_like || fixed_progress >= (token_progress < 0 ? n : token_progress))
    throw InputError(where, "", fixed_error);
  if (token_progress >= 0) throw InputError(where, "", token_error);
  // Every token is a number, there are just too many or too few of them.
  const int column = n > spec.numbers() ? tokens[static_cast<size_t>(spec.numbers())].column
                                        : static_cast<int>(text.size()) + 1;
  throw InputError(where, "",
                   "column " + std::to_string(column) + ": expected " +
                       std::to_string(spec.numbers()) + " numbers on this line (" + spec.summary() +
                       "), found " + std::to_string(n));
}

// The six counts of the header line; throws at `where`.
std::array<int, 6> read_counts(const std::string& text, const std::string& where) {
  std::array<int, 6> counts{};
  std::array<int, 6> columns{};
  bool fixed = text.size() >= kTitle + 12 && all_blank(text, kTitle + 12, text.size());
  for (int k = 0; fixed && k < 6; ++k) {
    const size_t c = kTitle + 2 * static_cast<size_t>(k);
    fixed = to_int(std::string_view(text).substr(c, 2), &counts[static_cast<size_t>(k)]);
    columns[static_cast<size_t>(k)] = static_cast<int>(c) + 1;
  }
  if (!fixed) {
    int k = 0;
    size_t i = kTitle;
    bool ok = text.size() > kTitle;
    while (ok && i < text.size()) {
      while (i < text.size() && is_blank(text[i])) ++i;
      if (i == text.size()) break;
      const size_t b = i;
      while (i < text.size() && !is_blank(text[i])) ++i;
      ok =
          k < 6 && to_int(std::string_view(text).substr(b, i - b), &counts[static_cast<size_t>(k)]);
      if (ok) columns[static_cast<size_t>(k)] = static_cast<int>(b) + 1;  // not past the 6th
      ++k;
    }
    if (!ok || k != 6)
      throw InputError(
          where, "",
          "column " + std::to_string(kTitle + 1) +
              ": expected the six counts ML NL MD ND MM NM (Mach numbers and angles of attack "
              "of the lift, drag and moment blocks) as 2-column integers in columns 31-42 after "
              "the 30-column title, found " +
              (text.size() > kTitle ? found(std::string_view(text).substr(kTitle))
                                    : std::string("the end of the line")));
  }
  for (size_t k = 0; k < 6; ++k)
    if (counts[k] < 1)
      throw InputError(where, "",
                       "column " + std::to_string(columns[k]) + ": " + kCountName[k] + " = " +
                           std::to_string(counts[k]) + "; expected a count of at least 1");
  return counts;
}

// The number as a 7-column C81 field if it fits (fixed notation, always with a decimal
// point, the leading zero dropped only when that makes it fit); else longer.
std::string fixed_text(double v) {
  char buf[400];  // the longest fixed-notation double (5e-324) takes 326 characters
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  std::string s(buf, r.ptr);
  if (s.find('.') == std::string::npos) s += s.size() + 2 <= kField ? ".0" : ".";
  if (s.size() > kField) {
    if (s.compare(0, 2, "0.") == 0)
      s.erase(0, 1);
    else if (s.compare(0, 3, "-0.") == 0)
      s.erase(1, 1);
  }
  return s;
}

template <typename F>
void for_each_number(const C81Data& d, F f) {
  for (const C81Block* b : {&d.lift, &d.drag, &d.moment}) {
    for (double m : b->mach) f(m);
    for (size_t i = 0; i < b->alpha_deg.size(); ++i) {
      f(b->alpha_deg[i]);
      for (double v : b->values[i]) f(v);
    }
  }
}

}  // namespace

void validate_c81(const C81Data& data, const std::string& source) {
  const Locator loc(source, nullptr);
  check_block(data.lift, 0, loc);
  check_block(data.drag, 1, loc);
  check_block(data.moment, 2, loc);
}

C81Data read_c81(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the airfoil table (C81 file)");
  return parse_c81(in, path);
}

C81Data parse_c81(std::istream& in, const std::string& name) {
  Lines lines(in, name);
  std::string text;
  if (!lines.next(&text))
    throw InputError(lines.where_end(), "",
                     "column 1: the file is empty; expected the C81 header (a 30-column title, "
                     "then the counts ML NL MD ND MM NM)");
  C81Data data;
  data.title = text.substr(0, std::min<size_t>(kTitle, text.size()));
  while (!data.title.empty() && is_blank(data.title.back())) data.title.pop_back();
  const std::array<int, 6> counts = read_counts(text, lines.where());

  C81Block* blocks[3] = {&data.lift, &data.drag, &data.moment};
  for (int b = 0; b < 3; ++b) {
    C81Block& block = *blocks[b];
    BlockPositions pos;
    LineSpec spec{LineSpec::kMach, b, 0, 0, 0, counts[2 * b], counts[2 * b + 1]};
    const int nm = spec.nm, na = spec.na;
    auto next_line = [&](const LineSpec& s) {
      if (!lines.next(&text))
        throw InputError(lines.where_end(), "",
                         "column 1: premature end of file; expected " + s.summary());
      return read_numbers(text, s, lines.where());
    };
    for (spec.first = 0; spec.first < nm; spec.first += kPerLine) {
      spec.count = std::min(kPerLine, nm - spec.first);
      for (const Number& n : next_line(spec)) {
        block.mach.push_back(n.value);
        pos.mach.push_back({lines.number(), n.column});
      }
    }
    for (int i = 0; i < na; ++i) {
      std::vector<double> values;
      std::vector<Position> where;
      spec.row = i;
      for (spec.first = 0; spec.first < nm; spec.first += kPerLine) {
        spec.kind = spec.first == 0 ? LineSpec::kRow : LineSpec::kContinuation;
        spec.count = std::min(kPerLine, nm - spec.first);
        const std::vector<Number> numbers = next_line(spec);
        size_t k = 0;
        if (spec.kind == LineSpec::kRow) {
          block.alpha_deg.push_back(numbers[0].value);
          k = 1;
        }
        for (; k < numbers.size(); ++k) values.push_back(numbers[k].value);
        for (const Number& n : numbers) where.push_back({lines.number(), n.column});
      }
      block.values.push_back(std::move(values));
      pos.rows.push_back(std::move(where));
    }
    check_block(block, b, Locator(name, &pos));
  }
  if (lines.next(&text)) {
    size_t c = 0;
    while (is_blank(text[c])) ++c;
    throw InputError(lines.where(), "",
                     "column " + std::to_string(c + 1) + ": unexpected " +
                         found(std::string_view(text).substr(c)) +
                         " after the moment (CM) block; expected the end of the file (do the "
                         "counts in the header match the rows?)");
  }
  return data;
}

void write_c81(const C81Data& data, std::ostream& out) {
  const std::string& title = data.title;
  if (title.size() > kTitle || title.find_first_of("\r\n") != std::string::npos ||
      (!title.empty() && is_blank(title.back())))
    throw std::invalid_argument("write_c81: the title '" + title +
                                "' cannot be written: expected at most 30 characters, no line "
                                "break and no trailing blank");
  try {
    validate_c81(data, "write_c81");
  } catch (const InputError& e) {
    throw std::invalid_argument(e.what());
  }

  bool standard = true;
  size_t wide = 0;
  for_each_number(data, [&](double v) {
    standard = standard && fixed_text(v).size() <= kField;
    wide = std::max(wide, shortest(v).size() + 1);
  });
  const size_t width = standard ? kField : wide;
  auto field = [&](double v) {
    const std::string s = standard ? fixed_text(v) : shortest(v);
    out << std::string(width - s.size(), ' ') << s;
  };
  const std::string lead(width, ' ');

  const C81Block* blocks[3] = {&data.lift, &data.drag, &data.moment};
  out << title << std::string(kTitle - title.size(), ' ');
  bool small = true;
  for (const C81Block* b : blocks)
    small = small && b->mach.size() <= 99 && b->alpha_deg.size() <= 99;
  if (small) {
    for (const C81Block* b : blocks) {
      for (size_t n : {b->mach.size(), b->alpha_deg.size()}) {
        const std::string s = std::to_string(n);
        out << std::string(2 - s.size(), ' ') << s;
      }
    }
  } else {
    out << ' ';  // with the blank below, columns 31-32 are blank: not the fixed layout
    for (const C81Block* b : blocks) out << ' ' << b->mach.size() << ' ' << b->alpha_deg.size();
  }
  out << '\n';
  for (const C81Block* b : blocks) {
    const size_t nm = b->mach.size();
    for (size_t first = 0; first < nm; first += kPerLine) {
      out << lead;
      for (size_t j = first; j < std::min(nm, first + kPerLine); ++j) field(b->mach[j]);
      out << '\n';
    }
    for (size_t i = 0; i < b->alpha_deg.size(); ++i) {
      field(b->alpha_deg[i]);
      for (size_t first = 0; first < nm; first += kPerLine) {
        if (first > 0) out << lead;
        for (size_t j = first; j < std::min(nm, first + kPerLine); ++j) field(b->values[i][j]);
        out << '\n';
      }
    }
  }
}

}  // namespace colibri
