// Seeded mutations of a JSON document (a case, a study or a shape file) for the fuzzer (fuzz_cli.cpp).
//
// The document is read once (nlohmann::ordered_json, so the mutant keeps the file's order) and never
// modified: a mutant is a set of patches on its nodes, written out by emit() as text. Text patches can say
// what no JSON value can hold (a repeated key, 100 000 levels of brackets, a number that overflows a double,
// a NUL byte after the document), and writing them out never recurses deeper than the original document.
//
// The operators (mutate() picks one to three):
//   extreme number   a number → 0, −1, ±1e308, 1e-320, 5e-324, 2^63, 2^64, 1e999, 1e-400, "NaN", ...
//   scaled number    a number × 10^±(1 … 9)
//   bad number text  a number → 01, .5, 1., +1, 0x10, NaN, Infinity (not JSON)
//   wrong type       any value → a string, null, true, {}, [], [1,2,3], ...
//   delete key / duplicate key / long key (a member renamed to a key of 0.1 … 2 MB)
//   huge array       an array → 10^3 … 10^6 copies of one of its elements
//   deep nesting     a value → wrapped in 64, 1000 or 100 000 levels of [ ] or {"a": }
//   swap             a value → a copy of another value of the document
//   special path     a "path" or "case" string → a FIFO, /dev/zero, /dev/null, a folder, a 100 MB file, ...
//   study pointer    a study's pointer → past an array's end, 100 000 levels deep, "", "/", ...
//   truncate / trailing bytes   the text cut at a random byte; a NUL then bytes, or text, after the document
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace demsph::verification::fuzz {

using Json = nlohmann::ordered_json;

enum class DocKind { Case, Study, Shape };

/// Text patches on the nodes of a document, by JSON pointer.
struct Patches {
  std::map<std::string, std::string> replace;    ///< node → raw JSON text in its place
  std::set<std::string> erase;                   ///< object member left out
  std::map<std::string, std::string> renameKey;  ///< object member → raw key text (quoted)
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> extra;  ///< object → raw members
  std::string suffix;                          ///< bytes after the document
  std::size_t truncateAt = std::string::npos;  ///< cut the text here
};

/// The document's text with the patches applied.
std::string emit(const Json& doc, const Patches& patches);

/// Files with which a "path" or "case" string is replaced (absolute paths, made by the fuzzer).
struct SpecialFiles {
  std::vector<std::string> paths;
};

struct Mutant {
  std::string text;
  std::vector<std::string>
      what;  ///< one line per operator applied, e.g. "extreme number /bodies/0/density = 1e308"
};

/// One mutant of `doc` (of `kind`) drawn with `rng`.
Mutant mutate(const Json& doc, DocKind kind, const SpecialFiles& special, std::mt19937_64& rng);

}  // namespace demsph::verification::fuzz
