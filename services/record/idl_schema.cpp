#include "idl_schema.hpp"

#include <algorithm>
#include <functional>

#include "idl_files.hpp"

namespace helix::record {

std::string strip_idl(std::string_view text, std::vector<std::string>& includes) {
  std::string out;
  std::string line;
  bool in_block = false;  // inside /* ... */
  std::size_t i = 0;
  auto end_line = [&] {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] == '#') {
      const std::string directive = "#include";
      if (line.compare(first, directive.size(), directive) == 0) {
        const std::size_t open = line.find('"', first);
        const std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
        if (close != std::string::npos) includes.push_back(line.substr(open + 1, close - open - 1));
      }
    } else if (first != std::string::npos) {
      line.erase(line.find_last_not_of(" \t\r") + 1);
      out += line;
      out += '\n';
    }
    line.clear();
  };
  bool in_string = false;
  while (i < text.size()) {
    const char c = text[i];
    const char d = i + 1 < text.size() ? text[i + 1] : '\0';
    if (in_block) {
      if (c == '*' && d == '/') {
        in_block = false;
        ++i;
      } else if (c == '\n') {
        end_line();
      }
    } else if (in_string) {
      line += c;
      if (c == '\\' && d != '\0') {
        line += d;
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '/' && d == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    } else if (c == '/' && d == '*') {
      in_block = true;
      ++i;
    } else if (c == '\n') {
      end_line();
    } else {
      line += c;
      in_string = c == '"';
    }
    ++i;
  }
  end_line();
  return out;
}

namespace {

bool defines(const std::string& text, const std::string& name) {
  for (const char* kind : {"struct ", "enum ", "union ", "typedef "}) {
    const std::string key = std::string(kind) + name;
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
      const std::size_t after = at + key.size();
      const bool word_start = at == 0 || text[at - 1] == ' ' || text[at - 1] == '\n';
      const bool word_end =
          after == text.size() || text[after] == ' ' || text[after] == '{' || text[after] == '\n';
      if (word_start && word_end) return true;
    }
  }
  return false;
}

}  // namespace

std::string idl_schema(std::string_view type) {
  const std::size_t colons = type.find("::");
  if (colons == std::string_view::npos || colons == 0 ||
      type.find("::", colons + 2) != std::string_view::npos) {
    throw IdlSchemaError("no IDL schema for '" + std::string(type) +
                         "': a recorded type is module::Name (helix::, foxglove::)");
  }
  const std::string module = "module " + std::string(type.substr(0, colons)) + " {";
  const std::string name(type.substr(colons + 2));
  struct File {
    std::string name, text;
    std::vector<std::string> includes;
  };
  std::vector<File> files;
  for (const idl::IdlFile& f : idl::idl_files()) {
    File file{std::string(f.name), {}, {}};
    file.text = strip_idl(f.text, file.includes);
    files.push_back(std::move(file));
  }
  const auto home = std::find_if(files.begin(), files.end(), [&](const File& f) {
    return f.text.find(module) != std::string::npos && defines(f.text, name);
  });
  if (home == files.end()) {
    throw IdlSchemaError("no IDL schema for '" + std::string(type) + "': no idl/*.idl defines " +
                         name + " in " + module.substr(0, module.size() - 2));
  }
  std::string schema;
  std::vector<std::string> done;
  const std::function<void(const File&)> add = [&](const File& f) {
    if (std::find(done.begin(), done.end(), f.name) != done.end()) return;
    done.push_back(f.name);
    for (const std::string& inc : f.includes) {
      const auto it =
          std::find_if(files.begin(), files.end(), [&](const File& g) { return g.name == inc; });
      if (it == files.end()) {
        throw IdlSchemaError(f.name + " includes " + inc + ", which is not an idl/*.idl");
      }
      add(*it);
    }
    schema += f.text;
  };
  add(*home);
  return schema;
}

}  // namespace helix::record
