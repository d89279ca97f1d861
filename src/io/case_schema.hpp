// The case file's schema: one table per map of a case (a section), one row per key, with its
// type, unit, default, accepted range or values, and meaning. It is written once, in
// case_schema.cpp; the reader validates against it (case_reader.cpp), and `colibri template`
// (case_template.cpp) and the key tables of docs/case_schema.md (case_schema_doc.cpp) are
// generated from it. Ranges that depend on another key (a station within the blade length)
// are checked by the reader; the table states them in words (`accepted`).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace colibri {

// Accepted interval of a number; infinite bounds are absent.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string text() const;  // "> 0", ">= 0", "in [-30, 30]", "" for any finite number
};

Range finite();
Range positive();
Range non_negative();
Range closed(double lo, double hi);
Range above(double lo);

// Shortest text of a number with 12 significant digits ("0.8", "1e-10").
std::string format_number(double x);

enum class KeyType {
  kText,          // any scalar, as text
  kChoice,        // one of `choices`
  kFlag,          // true | false
  kNumber,        // a finite number in `range`
  kInteger,       // an integer in [min, max]
  kNumbers,       // a list of `size` numbers, each in `range`
  kNumberList,    // a list of at least one number, each in `range`
  kNumberOrPair,  // a number, or a list [x, y] of them
  kMatrix,        // a 6x6 matrix: a list of 6 rows of 6 numbers
  kMap,           // a map: the section `section`
  kMapOrText,     // a map (the section `section`) or the path of a file holding one
  kList,          // a list of maps, each the section `section`
};

// One key of a section. Built by the functions below and the chained setters, e.g.
//   number("length", "m", positive()).required().example("10.0").means("...").
struct Key {
  std::string name;
  KeyType type = KeyType::kNumber;
  std::string unit;
  bool required = false;        // the docs say "required"; absent keys fail when read
  bool has_default = false;     // absent: default_number (numbers) or default_choice
  double default_number = 0.0;
  std::string default_choice;   // choices, flags and texts
  std::string default_text;     // the docs' default column, when not generated from the above
  Range range;                  // numbers
  int min = 0;                  // integers
  int max = std::numeric_limits<int>::max();
  std::vector<std::string> choices;
  int size = 0;                 // kNumbers
  std::string section;          // kMap, kMapOrText, kList: the section of the value
  std::string accepted;         // the docs' accepted column, when not generated (cross-key rules)
  std::string meaning;          // the docs' meaning column (markdown)
  std::string brief;            // the template's comment, when shorter than the meaning
  std::string example;          // the template's value (scalars and flow lists)
  std::vector<std::string> example_lines;  // the template's value as block lines (a matrix)
  std::vector<std::string> more_entries;   // kList: further entries in the template, lines
  bool commented = false;       // the template shows the key commented out (an alternative)

  Key& needed() { required = true; return *this; }
  Key& needed_when(const std::string& text) { default_text = text; return *this; }
  Key& defaults(double x) { has_default = true; default_number = x; return *this; }
  Key& defaults(const std::string& choice) {
    has_default = true;
    default_choice = choice;
    return *this;
  }
  Key& default_is(const std::string& text) { default_text = text; return *this; }
  Key& accepts(const std::string& text) { accepted = text; return *this; }
  Key& means(const std::string& text) { meaning = text; return *this; }
  Key& briefly(const std::string& text) { brief = text; return *this; }
  Key& example_value(const std::string& text) { example = text; return *this; }
  Key& example_block(const std::vector<std::string>& lines) { example_lines = lines; return *this; }
  Key& more(const std::vector<std::string>& entries) { more_entries = entries; return *this; }
  Key& optional_in_template() { commented = true; return *this; }
};

Key text_key(const std::string& name);
Key choice_key(const std::string& name, const std::vector<std::string>& choices);
Key flag_key(const std::string& name);
Key number_key(const std::string& name, const std::string& unit, const Range& range);
Key integer_key(const std::string& name, int min, int max);
Key numbers_key(const std::string& name, int size, const std::string& unit, const Range& range);
Key number_list_key(const std::string& name, const std::string& unit, const Range& range);
Key number_or_pair_key(const std::string& name, const std::string& unit, const Range& range);
Key matrix_key(const std::string& name, const std::string& unit);
Key map_key(const std::string& name, const std::string& section);
Key map_or_text_key(const std::string& name, const std::string& section);
Key list_key(const std::string& name, const std::string& section);

// One map of a case: its name (the dotted key path, "[i]" for list entries, e.g.
// rotor.blade.sections[i]; "case" for the top level) and its keys, in the order the messages
// and the template list them.
struct Section {
  std::string name;
  std::vector<Key> keys;

  const Key* find(const std::string& key) const;  // nullptr if the section has no such key
  const Key& key(const std::string& key) const;   // a key the section has (asserted)
  std::vector<std::string> key_names() const;
};

const std::vector<Section>& case_schema();
const Section& schema_section(const std::string& name);  // a section the schema has (asserted)

// The table of a section in docs/case_schema.md (markdown).
std::string schema_table(const Section& section);
// `doc` with the text between each "<!-- schema: NAME -->" line and the next
// "<!-- end schema -->" line replaced by schema_table(NAME), or for NAME "sweep.parameter" by
// the table of the parameters a parameter sweep can vary (spec/sweep_parameter.hpp). Throws
// std::runtime_error when a block names no section, a block is not closed, or a section has
// no block.
std::string regenerate_schema_doc(const std::string& doc);
// Every section's table between its markers: the blocks to paste into a new doc.
std::string schema_tables();

}  // namespace colibri
