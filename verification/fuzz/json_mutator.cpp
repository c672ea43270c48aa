#include "fuzz/json_mutator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demsph::verification::fuzz {

namespace {

std::string escapeToken(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

void emitNode(const Json& j, const std::string& ptr, const Patches& p, std::string& out) {
  if (const auto it = p.replace.find(ptr); it != p.replace.end()) {
    out += it->second;
    return;
  }
  if (j.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      const std::string member = ptr + "/" + escapeToken(key);
      if (p.erase.count(member)) continue;
      if (!first) out += ", ";
      first = false;
      const auto renamed = p.renameKey.find(member);
      out += renamed != p.renameKey.end() ? renamed->second : Json(key).dump();
      out += ": ";
      emitNode(value, member, p, out);
    }
    if (const auto it = p.extra.find(ptr); it != p.extra.end()) {
      for (const auto& [key, value] : it->second) {
        if (!first) out += ", ";
        first = false;
        out += key + ": " + value;
      }
    }
    out += '}';
  } else if (j.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i) out += ", ";
      emitNode(j[i], ptr + "/" + std::to_string(i), p, out);
    }
    out += ']';
  } else {
    out += j.dump();
  }
}

struct Node {
  std::string pointer;
  const Json* value = nullptr;
  std::string key;      ///< the member's key ("" for an array element or the root)
  bool member = false;  ///< an object member
};

void collect(const Json& j, const std::string& ptr, const std::string& key, bool member,
             std::vector<Node>& out) {
  out.push_back(Node{ptr, &j, key, member});
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) collect(v, ptr + "/" + escapeToken(k), k, true, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collect(j[i], ptr + "/" + std::to_string(i), "", false, out);
  }
}

std::string parentOf(const std::string& ptr) {
  return ptr.substr(0, ptr.rfind('/'));
}

template <class T>
const T& pick(const std::vector<T>& v, std::mt19937_64& rng) {
  return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
}

std::string shortText(const std::string& s) {
  return s.size() > 60 ? s.substr(0, 60) + "..." : s;
}

const std::vector<std::string> kExtremes = {"0",
                                            "-1",
                                            "1e308",
                                            "-1e308",
                                            "1e-320",
                                            "5e-324",
                                            "-0.0",
                                            "9223372036854775808",
                                            "18446744073709551616",
                                            "1e999",
                                            "-1e999",
                                            "1e-400",
                                            "\"NaN\"",
                                            "\"inf\"",
                                            "\"-Infinity\"",
                                            "2147483648",
                                            "1e16",
                                            "1e-16",
                                            "0.5",
                                            "3",
                                            "1e-9",
                                            "1e9",
                                            "-1e-300",
                                            "4294967296"};
const std::vector<std::string> kBadNumbers = {"01",  ".5",       "1.", "+1", "0x10",
                                              "NaN", "Infinity", "-",  "1e", "1e+"};
const std::vector<std::string> kWrongTypes = {"\"x\"",
                                              "null",
                                              "true",
                                              "{}",
                                              "[]",
                                              "[1,2,3]",
                                              "{\"type\":\"x\"}",
                                              "1.5",
                                              "-7",
                                              "\"\"",
                                              "[[0,0,0],[1,1,1]]",
                                              "false"};
const std::vector<std::string> kTrailing = {std::string("\0", 1),
                                            std::string("\0garbage{", 9),
                                            " x",
                                            "}",
                                            "{}",
                                            "\n\n",
                                            "[]",
                                            std::string("\n\0\0\0", 4),
                                            ",",
                                            " 1"};

std::string deep(const std::string& inner, std::size_t n, bool objects) {
  std::string out;
  out.reserve(inner.size() + n * (objects ? 7 : 2));
  for (std::size_t i = 0; i < n; ++i) out += objects ? "{\"a\": " : "[";
  out += inner;
  for (std::size_t i = 0; i < n; ++i) out += objects ? '}' : ']';
  return out;
}

}  // namespace

std::string emit(const Json& doc, const Patches& patches) {
  std::string out;
  emitNode(doc, "", patches, out);
  out += patches.suffix;
  if (patches.truncateAt < out.size()) out.resize(patches.truncateAt);
  return out;
}

Mutant mutate(const Json& doc, DocKind kind, const SpecialFiles& special, std::mt19937_64& rng) {
  std::vector<Node> nodes;
  collect(doc, "", "", false, nodes);
  std::vector<const Node*> numbers, members, arrays, strings, paths, pointers;
  for (const Node& n : nodes) {
    if (n.value->is_number()) numbers.push_back(&n);
    if (n.member) members.push_back(&n);
    if (n.value->is_array() && !n.value->empty()) arrays.push_back(&n);
    if (n.value->is_string()) strings.push_back(&n);
    if (n.value->is_string() && (n.key == "path" || (kind == DocKind::Study && n.key == "case")))
      paths.push_back(&n);
    if (kind == DocKind::Study && n.value->is_string() && n.key == "pointer") pointers.push_back(&n);
  }
  Patches p;
  Mutant m;
  auto any = [&]() -> const Node& {
    return nodes[std::uniform_int_distribution<std::size_t>(0, nodes.size() - 1)(rng)];
  };
  auto replace = [&](const Node& n, const std::string& text, const std::string& op) {
    p.replace[n.pointer] = text;
    m.what.push_back(op + " " + (n.pointer.empty() ? "(root)" : n.pointer) + " = " + shortText(text));
  };
  // Weights of the operators, in the order of the switch below.
  std::discrete_distribution<int> op({30, 6, 4, 12, 7, 6, 3, 5, 4, 5, 6, 3, 5, 5});
  const int count = std::discrete_distribution<int>({70, 20, 10})(rng) + 1;
  for (int k = 0; k < count; ++k) {
    switch (op(rng)) {
      case 0:  // extreme number
        if (!numbers.empty()) replace(*pick(numbers, rng), pick(kExtremes, rng), "extreme number");
        break;
      case 1:  // scaled number
        if (!numbers.empty()) {
          const Node& n = *pick(numbers, rng);
          const int e = std::uniform_int_distribution<int>(1, 9)(rng) * (rng() % 2 ? 1 : -1);
          std::ostringstream text;
          text.precision(17);
          text << n.value->get<double>() * std::pow(10.0, e);
          replace(n, std::isfinite(n.value->get<double>() * std::pow(10.0, e)) ? text.str() : "1e308",
                  "scaled number");
        }
        break;
      case 2:  // bad number text
        if (!numbers.empty()) replace(*pick(numbers, rng), pick(kBadNumbers, rng), "bad number text");
        break;
      case 3:  // wrong type
        replace(any(), pick(kWrongTypes, rng), "wrong type");
        break;
      case 4:  // delete key
        if (!members.empty()) {
          const Node& n = *pick(members, rng);
          p.erase.insert(n.pointer);
          m.what.push_back("delete key " + n.pointer);
        }
        break;
      case 5:  // duplicate key
        if (!members.empty()) {
          const Node& n = *pick(members, rng);
          const std::string value = rng() % 2 ? n.value->dump() : pick(kExtremes, rng);
          p.extra[parentOf(n.pointer)].emplace_back(Json(n.key).dump(), value);
          m.what.push_back("duplicate key " + n.pointer + " = " + shortText(value));
        }
        break;
      case 6:  // long key
        if (!members.empty()) {
          const Node& n = *pick(members, rng);
          const std::size_t length = std::uniform_int_distribution<std::size_t>(100000, 2000000)(rng);
          std::string key(length + 2, 'K');
          key.front() = key.back() = '"';
          p.renameKey[n.pointer] = key;
          m.what.push_back("long key " + n.pointer + " renamed to " + std::to_string(length) + " x 'K'");
        }
        break;
      case 7:  // huge array
        if (!arrays.empty()) {
          const Node& n = *pick(arrays, rng);
          const std::string element = (*n.value)[rng() % n.value->size()].dump();
          // 10^3 … 10^6 copies, at most 4 MB of text.
          const auto copies = std::min(
              static_cast<std::size_t>(std::pow(10.0, std::uniform_real_distribution<double>(3, 6)(rng))),
              std::size_t(4000000) / (element.size() + 1) + 1);
          std::string text = "[";
          text.reserve(copies * (element.size() + 1) + 2);
          for (std::size_t i = 0; i < copies; ++i) text += (i ? "," : "") + element;
          p.replace[n.pointer] = text + "]";
          m.what.push_back("huge array " + n.pointer + " = " + std::to_string(copies) + " copies of " +
                           shortText(element));
        }
        break;
      case 8: {  // deep nesting
        const Node& n = any();
        const std::size_t depth = std::vector<std::size_t>{64, 1000, 100000}[rng() % 3];
        const bool objects = rng() % 2;
        p.replace[n.pointer] = deep(n.value->dump(), depth, objects);
        m.what.push_back("deep nesting " + (n.pointer.empty() ? std::string("(root)") : n.pointer) + " in " +
                         std::to_string(depth) + (objects ? " objects" : " arrays"));
        break;
      }
      case 9: {  // swap
        const Node& a = any();
        const Node& b = any();
        if (&a != &b && b.value->dump().size() < 100000) replace(a, b.value->dump(), "swap");
        break;
      }
      case 10:  // special path
        if (!paths.empty() && !special.paths.empty())
          replace(*pick(paths, rng), Json(pick(special.paths, rng)).dump(), "special path");
        else if (!strings.empty())
          replace(*pick(strings, rng), pick(kWrongTypes, rng), "wrong type");
        break;
      case 11:  // study pointer (or, elsewhere, a string made long)
        if (!pointers.empty()) {
          const std::vector<std::string> bad = {"/bodies/100000000",
                                                "/bodies/-1",
                                                "",
                                                "/",
                                                "/~2",
                                                "/time/end/x",
                                                "/bodies/0/shape/level",
                                                "/fluid/spacing",
                                                "/model/kernel",
                                                "/monitors/x/type",
                                                "/fluid/region/box/1/0",
                                                "/bodies/1",
                                                "/time/dt",
                                                "/dem/impact_speed"};
          const std::size_t which = rng() % (bad.size() + 1);
          std::string ptr;
          if (which == bad.size()) {
            for (int i = 0; i < 100000; ++i) ptr += "/a";
          } else {
            ptr = bad[which];
          }
          replace(*pick(pointers, rng), Json(ptr).dump(), "study pointer");
        } else if (!strings.empty()) {
          replace(
              *pick(strings, rng),
              Json(std::string(std::uniform_int_distribution<std::size_t>(1000, 1000000)(rng), 'S')).dump(),
              "long string");
        }
        break;
      case 12:  // truncate
        p.truncateAt = std::uniform_int_distribution<std::size_t>(0, doc.dump().size())(rng);
        m.what.push_back("truncate at byte " + std::to_string(p.truncateAt));
        break;
      case 13: {  // trailing bytes
        const std::string& s = pick(kTrailing, rng);
        p.suffix += s;
        std::string shown;
        for (char c : s)
          shown += c == '\0' ? std::string("\\0") : c == '\n' ? std::string("\\n") : std::string(1, c);
        m.what.push_back("trailing bytes \"" + shown + "\"");
        break;
      }
    }
  }
  if (m.what.empty()) replace(any(), "null", "wrong type");
  m.text = emit(doc, p);
  return m;
}

}  // namespace demsph::verification::fuzz
