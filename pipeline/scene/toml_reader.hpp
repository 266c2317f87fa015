// What every hand-written TOML file of Pipette's is read with (scene files, assignment files):
// errors at the file, line and column of the value, a table's keys checked against the ones it
// takes (a typo is an error, not a silently ignored setting), and the typed values both need.
// `Error` is the file kind's exception, constructed from (file, line, column, message).
#pragma once
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

namespace pipette::pipeline {

template <class Error>
class TomlReader {
 public:
  explicit TomlReader(std::string path) : path_(std::move(path)), dir_(std::filesystem::path(path_).parent_path()) {}

  // The file's text as TOML; a syntax error is an Error at its line and column.
  static toml::table parse(std::string_view text, const std::string& path) {
    try {
      return toml::parse(text, path);
    } catch (const toml::parse_error& e) {
      throw Error(path, int(e.source().begin.line), int(e.source().begin.column), std::string(e.description()));
    }
  }

  [[noreturn]] void fail(const toml::node& at, const std::string& message) const { fail(at.source(), message); }
  [[noreturn]] void fail(const toml::source_region& r, const std::string& message) const {
    throw Error(path_, int(r.begin.line), int(r.begin.column), message);
  }

  // Every key of `t` must be in `known`.
  void checkKeys(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& where) const {
    for (auto&& [key, node] : t) {
      bool ok = false;
      for (std::string_view k : known) ok = ok || key.str() == k;
      if (ok) continue;
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(key.source(), "unknown key '" + std::string(key.str()) + "' in " + where + " (it takes: " + list + ")");
    }
  }

  bool boolean(const toml::node& n, const std::string& what) const {
    if (auto v = n.value<bool>(); v && n.is_boolean()) return *v;
    fail(n, what + " must be true or false");
  }

  std::string string(const toml::node& n, const std::string& what) const {
    if (auto v = n.value<std::string>(); v && n.is_string()) return *v;
    fail(n, what + " must be a string (in double quotes)");
  }

  const std::string& path() const { return path_; }

 protected:
  // The file's folder: relative paths in it are relative to that.
  const std::filesystem::path& directory() const { return dir_; }

 private:
  std::string path_;
  std::filesystem::path dir_;
};

}  // namespace pipette::pipeline
