// libFuzzer target for the case reader (io/case_reader.hpp).
//
// read_case takes a path, so each input is written to case.yaml in a sandbox directory made
// once per process (under $TMPDIR, removed at exit). The sandbox also holds, under their bare
// names, the files the seed cases refer to (the blades of models/ and tests/data, the airfoil
// tables of airfoils/ and tests/data); fuzz/seeds.sh cuts the seeds' paths to those names. Any
// input must give a CaseSpec or an InputError; anything else is a finding.
//
// The reader opens the files a case names (a blade file; an airfoil table is only checked to
// exist). So that the fuzzer never reads outside the sandbox, an input is refused (return -1:
// not added to the corpus) if some scalar in it names an existing file outside the sandbox.
// The scalars come from the YAML parser's events (an alias repeats no scalar), with a limit on
// the events above the reader's own (io/case_reader.cpp): an input the reader parses to its
// end is checked to its end, and one it stops at fails there before any file is opened.
#include <unistd.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/case_reader.hpp"
#include "spec/input_error.hpp"

namespace {

namespace fs = std::filesystem;

class Sandbox {
 public:
  Sandbox() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/colibri-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) std::abort();
    dir_ = fs::canonical(pattern);
    const fs::path source(COLIBRI_SOURCE_DIR);
    for (const fs::path& from :
         {source / "models", source / "airfoils", source / "tests" / "data" / "good" / "blades",
          source / "tests" / "data" / "bad" / "include",
          source / "tests" / "data" / "broken_c81"}) {
      for (const fs::directory_entry& e : fs::directory_iterator(from)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".yaml" || ext == ".c81")
          fs::copy_file(e.path(), dir_ / e.path().filename(), fs::copy_options::skip_existing);
      }
    }
    case_file_ = (dir_ / "case.yaml").string();
  }
  ~Sandbox() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  const fs::path& dir() const { return dir_; }
  const std::string& case_file() const { return case_file_; }

  // True if `name`, read as the reader reads a path (relative to the case's directory),
  // names an existing file outside the sandbox.
  bool escapes(const std::string& name) const {
    std::error_code ec;
    const fs::path p(name);
    const fs::path full = p.is_absolute() ? p : dir_ / p;
    if (!fs::exists(full, ec)) return false;
    const fs::path real = fs::weakly_canonical(full, ec);
    if (ec) return true;
    const std::string inside = dir_.string() + "/";
    return real.string().compare(0, inside.size(), inside) != 0;
  }

 private:
  fs::path dir_;
  std::string case_file_;
};

// Stops at the first scalar that names a file outside the sandbox, or after `limit` events.
class PathCheck : public YAML::EventHandler {
 public:
  PathCheck(const Sandbox& box, std::size_t limit) : box_(box), limit_(limit) {}
  bool escapes() const { return escapes_; }

  void OnDocumentStart(const YAML::Mark&) override { count(); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { count(); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { count(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    count();
    if (value.find('/') != std::string::npos && box_.escapes(value)) {
      escapes_ = true;
      throw Stop();
    }
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    count();
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    count();
  }
  void OnMapEnd() override {}

  struct Stop {};

 private:
  void count() {
    if (++events_ > limit_) throw Stop();
  }
  const Sandbox& box_;
  std::size_t limit_;
  std::size_t events_ = 0;
  bool escapes_ = false;
};

// True if some scalar of `text` names a file outside the sandbox.
bool escapes(const std::string& text, const Sandbox& box) {
  // A '/' in a scalar is written as '/' or as an escape in a double-quoted scalar.
  if (text.find('/') == std::string::npos && text.find('\\') == std::string::npos) return false;
  std::istringstream in(text);
  YAML::Parser parser(in);
  PathCheck check(box, 16 * (text.size() + 8));  // the reader stops at 8 (text.size() + 8)
  try {
    while (parser.HandleNextDocument(check)) {
    }
  } catch (const PathCheck::Stop&) {
  } catch (const YAML::Exception&) {
    // The reader stops at the same syntax error, before it opens any file.
  }
  return check.escapes();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Sandbox box;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (escapes(text, box)) return -1;
  {
    std::ofstream out(box.case_file(), std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out) std::abort();
  }
  try {
    colibri::read_case(box.case_file());
  } catch (const colibri::InputError&) {
  }
  return 0;
}
