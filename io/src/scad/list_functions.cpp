// The list built-ins: len, concat, lookup and search (all of its forms).

#include <cmath>
#include <cstdint>
#include <vector>

#include "function_args.h"
#include "utf8.h"

namespace coons::io::scad {
namespace {

// OpenSCAD converts search()'s counts with a C cast to unsigned int: negatives wrap around
// (to "no limit"), NaN and non-numbers give 0.
std::uint32_t ToUnsigned(const Value& v) {
  if (!v.IsNumber()) return 0;
  const double d = std::trunc(v.AsNumber());
  if (!(d > -9223372036854775808.0 && d < 9223372036854775808.0)) return 0;
  return static_cast<std::uint32_t>(static_cast<std::int64_t>(d));
}

const Value::Vector& VectorOrEmpty(const Value& v) {
  static const Value::Vector kEmpty;
  return v.IsVector() ? v.AsVector() : kEmpty;
}

std::vector<char32_t> CodePoints(std::string_view s) {
  std::vector<char32_t> out;
  for (std::string_view c : Utf8Chars(s)) out.push_back(Utf8FirstCodePoint(c));
  return out;
}

Value Indices(std::vector<double> indices) {
  Value::Vector out;
  out.reserve(indices.size());
  for (double i : indices) out.push_back(Value::Number(i));
  return Value::Vec(std::move(out));
}

// search(string, string): per character of `find`, the positions of that character.
Value SearchStringInString(const std::string& find, const std::string& table,
                           std::uint32_t perMatch) {
  const std::vector<char32_t> f = CodePoints(find);
  const std::vector<char32_t> t = CodePoints(table);
  Value::Vector out;
  for (char32_t c : f) {
    std::vector<double> matches;
    for (std::size_t j = 0; j < t.size(); ++j) {
      if (c != t[j]) continue;
      if (perMatch == 1) {
        out.push_back(Value::Number(static_cast<double>(j)));
        break;
      }
      matches.push_back(static_cast<double>(j));
      if (perMatch > 1 && matches.size() >= perMatch) break;
    }
    if (perMatch != 1) out.push_back(Indices(std::move(matches)));
  }
  return Value::Vec(std::move(out));
}

// search(string, list): per character of `find`, the entries whose column `column` starts
// with that character. An entry without that column stops the search with a warning.
Value SearchStringInList(FunctionCall& call, const std::string& find, const Value::Vector& table,
                         std::uint32_t perMatch, std::uint32_t column) {
  const std::vector<char32_t> f = CodePoints(find);
  Value::Vector out;
  for (char32_t c : f) {
    std::vector<double> matches;
    for (std::size_t j = 0; j < table.size(); ++j) {
      const Value::Vector& entry = VectorOrEmpty(table[j]);
      if (entry.size() <= column) {
        call.diag.Warning("Invalid entry in search vector at index " + std::to_string(j) +
                              ", required number of values in the entry: " +
                              std::to_string(std::uint64_t{column} + 1) + ". Invalid entry: " +
                              table[j].ToEchoString(kMaxStringBytes).value_or("..."),
                          call.loc);
        return Value::Vec(Value::Vector{});
      }
      const Value& key = entry[column];
      if (!key.IsString() || Utf8FirstCodePoint(key.AsString()) != c) continue;
      if (perMatch == 1) {
        out.push_back(Value::Number(static_cast<double>(j)));
        break;
      }
      matches.push_back(static_cast<double>(j));
      if (perMatch > 1 && matches.size() >= perMatch) break;
    }
    if (perMatch != 1) out.push_back(Indices(std::move(matches)));
  }
  return Value::Vec(std::move(out));
}

// Whether `entry` matches `find`: the entry itself (column 0 only) or its column `column`.
bool EntryMatches(const Value& find, const Value& entry, std::uint32_t column) {
  if (column == 0 && find == entry) return true;
  const Value::Vector& items = VectorOrEmpty(entry);
  return column < items.size() && find == items[column];
}

}  // namespace

Result<Value> BuiltinLen(FunctionCall& call) {
  if (call.args.size() == 1 && call.args[0].value.IsVector()) {
    return Value::Number(static_cast<double>(call.args[0].value.AsVector().size()));
  }
  if (!CheckTypes(call, {Value::Type::kString})) return Value();
  return Value::Number(static_cast<double>(Utf8Length(call.args[0].value.AsString())));
}

Result<Value> BuiltinConcat(FunctionCall& call) {
  // Vectors are spliced in, other values appended as elements.
  std::size_t total = 0;
  for (const Argument& arg : call.args) {
    total += arg.value.IsVector() ? arg.value.AsVector().size() : 1;
  }
  if (total > kMaxListElements) return LimitError(call, "list length", kMaxListElements);
  if (call.args.size() == 1 && call.args[0].value.IsVector()) return call.args[0].value;
  Value::Vector out;
  out.reserve(total);
  for (const Argument& arg : call.args) {
    if (arg.value.IsVector()) {
      const Value::Vector& items = arg.value.AsVector();
      out.insert(out.end(), items.begin(), items.end());
    } else {
      out.push_back(arg.value);
    }
  }
  return Value::Vec(std::move(out));
}

Result<Value> BuiltinLookup(FunctionCall& call) {
  // lookup(key, [[k0, v0], [k1, v1], ...]): linear interpolation between the nearest keys
  // below and above, clamped to the extreme entries. Entries that are not two numbers are
  // skipped (the first must be valid).
  if (!CheckTypes(call, {Value::Type::kNumber, Value::Type::kVector})) return Value();
  const double p = call.args[0].value.AsNumber();
  if (!std::isfinite(p)) {
    call.diag.Warning(
        "lookup(" + call.args[0].value.ToEchoString() + ", ...) first argument is not a number",
        call.loc);
    return Value();
  }
  const Value::Vector& table = call.args[1].value.AsVector();
  if (table.empty() || !table[0].IsNumberVector(2)) return Value();
  double lowP = table[0].AsVector()[0].AsNumber();
  double lowV = table[0].AsVector()[1].AsNumber();
  double highP = lowP;
  double highV = lowV;
  for (std::size_t i = 1; i < table.size(); ++i) {
    if (!table[i].IsNumberVector(2)) continue;
    const double thisP = table[i].AsVector()[0].AsNumber();
    const double thisV = table[i].AsVector()[1].AsNumber();
    if (thisP <= p && (thisP > lowP || lowP > p)) {
      lowP = thisP;
      lowV = thisV;
    }
    if (thisP >= p && (thisP < highP || highP < p)) {
      highP = thisP;
      highV = thisV;
    }
  }
  if (p <= lowP) return Value::Number(highV);
  if (p >= highP) return Value::Number(lowV);
  const double f = (p - lowP) / (highP - lowP);
  return Value::Number(highV * f + lowV * (1 - f));
}

Result<Value> BuiltinSearch(FunctionCall& call) {
  // search(match, table[, num_returns_per_match = 1[, index_col_num = 0]]).
  if (call.args.size() < 2 || call.args.size() > 4) {
    WarnArgCount(call, "between 2 and 4");
    return Value();
  }
  const Value& find = call.args[0].value;
  const Value& table = call.args[1].value;
  const std::uint32_t perMatch = call.args.size() > 2 ? ToUnsigned(call.args[2].value) : 1;
  const std::uint32_t column = call.args.size() > 3 ? ToUnsigned(call.args[3].value) : 0;
  const Value::Vector& entries = VectorOrEmpty(table);

  if (find.IsNumber()) {
    std::vector<double> matches;
    for (std::size_t j = 0; j < entries.size(); ++j) {
      if (!EntryMatches(find, entries[j], column)) continue;
      matches.push_back(static_cast<double>(j));
      if (perMatch != 0 && matches.size() >= perMatch) break;
    }
    return Indices(std::move(matches));
  }
  if (find.IsString()) {
    if (table.IsString()) return SearchStringInString(find.AsString(), table.AsString(), perMatch);
    return SearchStringInList(call, find.AsString(), entries, perMatch, column);
  }
  if (find.IsVector()) {
    Value::Vector out;
    for (const Value& f : find.AsVector()) {
      std::vector<double> matches;
      bool first = false;
      for (std::size_t j = 0; j < entries.size(); ++j) {
        if (!EntryMatches(f, entries[j], column)) continue;
        if (perMatch == 1) {
          out.push_back(Value::Number(static_cast<double>(j)));
          first = true;
          break;
        }
        matches.push_back(static_cast<double>(j));
        if (perMatch > 1 && matches.size() >= perMatch) break;
      }
      // With one match per element OpenSCAD lists the index itself, or [] for none.
      if (!(perMatch == 1 && first)) out.push_back(Indices(std::move(matches)));
    }
    return Value::Vec(std::move(out));
  }
  return Value();
}

}  // namespace coons::io::scad
