#pragma once
// Values of the OpenSCAD scene language (private to io).
//
// A Value is small (a tag and one word of payload or a shared pointer) and cheap to copy:
// strings, vectors and closures are immutable and shared. Ownership of this file: the values
// part of the language (value.cpp, operators.cpp, number_format.cpp).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace coons::io::scad {

/// A function literal with its captured scope; defined by the evaluator.
struct Closure;

/// Size limits that keep an evaluation from exhausting memory; passing one is a located
/// kLimitExceeded error. A list holds at most kMaxListElements elements (512 MiB of values);
/// a string, and the text of echo() or str(), at most kMaxStringBytes bytes.
inline constexpr std::size_t kMaxListElements = std::size_t{1} << 24;
inline constexpr std::size_t kMaxStringBytes = std::size_t{1} << 28;

/// OpenSCAD's [begin : step : end] range. Iteration follows OpenSCAD's development branch:
/// begin, begin + step, ... while <= end (step > 0) or >= end (step < 0); a zero or
/// non-finite step, or a step pointing away from end, gives no elements.
struct Range {
  double begin = 0.0;
  double step = 1.0;
  double end = 0.0;
  /// Number of elements as OpenSCAD iterates them (floor((end - begin) / step) + 1, or 0;
  /// 0 for [x : 0 : x]); saturates at kMaxCount for huge or infinite ranges and for a zero
  /// step between different bounds (OpenSCAD's uint32 maximum, which its "too many elements
  /// (4294967295)" warnings print).
  std::size_t Count() const;
  /// OpenSCAD's numValues(): as Count() but 1 for [x : 0 : x]; what range comparisons use.
  std::size_t NumValues() const;
  static constexpr std::size_t kMaxCount = 4294967295u;
  /// Element i (precondition: i < Count()): begin, then begin + i * step (the first is begin
  /// itself, so that [0 : inf : 1] starts at 0 as in OpenSCAD, not at 0 * inf).
  double At(std::size_t i) const { return i == 0 ? begin : begin + static_cast<double>(i) * step; }
  bool operator==(const Range&) const = default;
};

class Value {
 public:
  enum class Type : std::uint8_t { kUndef, kBool, kNumber, kString, kVector, kRange, kFunction };
  using Vector = std::vector<Value>;

  Value() noexcept {}  ///< undef
  Value(const Value& o) : type_(o.type_) { CopyFrom(o); }
  Value(Value&& o) noexcept : type_(o.type_) { MoveFrom(o); }
  Value& operator=(const Value& o) {
    if (this != &o) {
      Value copy(o);  // first: `o` may live inside what this value releases
      *this = std::move(copy);
    }
    return *this;
  }
  Value& operator=(Value&& o) noexcept {
    if (this == &o) return *this;
    if (type_ <= Type::kNumber) {
      type_ = o.type_;
      MoveFrom(o);
      return *this;
    }
    // `o` may live inside what this value releases: release the old payload after taking o's.
    Value old(std::move(*this));
    type_ = o.type_;
    MoveFrom(o);
    return *this;
  }
  ~Value() {
    if (type_ > Type::kNumber) Release();
  }

  static Value Bool(bool b) {
    Value v;
    v.type_ = Type::kBool;
    v.u_.b = b;
    return v;
  }
  static Value Number(double d) {
    Value v;
    v.type_ = Type::kNumber;
    v.u_.d = d;
    return v;
  }
  static Value String(std::string s);
  static Value Vec(Vector items);
  static Value Vec(std::shared_ptr<const Vector> items);
  static Value FromRange(Range r);
  static Value Function(std::shared_ptr<const Closure> f);

  Type type() const { return type_; }
  bool IsUndef() const { return type() == Type::kUndef; }
  bool IsBool() const { return type() == Type::kBool; }
  bool IsNumber() const { return type() == Type::kNumber; }
  bool IsString() const { return type() == Type::kString; }
  bool IsVector() const { return type() == Type::kVector; }
  bool IsRange() const { return type() == Type::kRange; }
  bool IsFunction() const { return type() == Type::kFunction; }

  /// Accessors; precondition: the matching Is*().
  /// (A wrong type throws std::bad_variant_access, an internal error.)
  bool AsBool() const { return Check(Type::kBool).u_.b; }
  double AsNumber() const { return Check(Type::kNumber).u_.d; }
  const std::string& AsString() const { return *Check(Type::kString).u_.s; }
  const Vector& AsVector() const { return *Check(Type::kVector).u_.v; }
  const std::shared_ptr<const Vector>& VectorPtrOf() const { return Check(Type::kVector).u_.v; }
  const Range& AsRange() const { return *Check(Type::kRange).u_.r; }
  const std::shared_ptr<const Closure>& AsFunction() const { return Check(Type::kFunction).u_.c; }

  /// True for a finite or infinite number (not NaN).
  bool IsNumberNotNan() const;
  /// True for a vector of exactly `n` numbers (any length when n < 0).
  bool IsNumberVector(int n = -1) const;

  /// OpenSCAD truthiness: undef, false, 0, NaN?, "" and [] are false (follow OpenSCAD:
  /// NaN is true, a range is true).
  bool Truthy() const;
  /// OpenSCAD's type name as warnings print it: "undefined", "bool", "number", "string",
  /// "vector", "range", "function".
  const char* TypeName() const;
  static const char* TypeName(Type type);

  /// OpenSCAD's ==: same type and equal contents (numbers by ==, so NaN != NaN; vectors
  /// elementwise; functions by identity); values of different types are unequal.
  bool operator==(const Value& other) const;

  /// The text echo() prints for the value: numbers as FormatNumber, strings quoted and
  /// escaped as OpenSCAD echoes them, vectors "[1, 2, 3]", ranges "[0 : 1 : 5]", undef
  /// "undef", functions as OpenSCAD prints them.
  std::string ToEchoString() const;
  /// The text str() gives: as ToEchoString, but a top-level string is not quoted.
  std::string ToStrString() const;
  /// As ToEchoString / ToStrString, but nullopt as soon as the text passes `maxBytes` (a
  /// vector that shares its subvectors can print exponentially long).
  std::optional<std::string> ToEchoString(std::size_t maxBytes) const;
  std::optional<std::string> ToStrString(std::size_t maxBytes) const;

 private:
  using StringPtr = std::shared_ptr<const std::string>;
  using VectorPtr = std::shared_ptr<const Vector>;
  using ClosurePtr = std::shared_ptr<const Closure>;
  // Ranges are rare and three words long: held by pointer, they keep a Value at 24 bytes.
  using RangePtr = std::shared_ptr<const Range>;
  // A tagged union rather than std::variant: copies, moves and destruction of numbers and
  // bools (most values) are then a branch and a word, not a visit through a jump table.
  union Payload {
    bool b;
    double d;
    StringPtr s;
    VectorPtr v;
    RangePtr r;
    ClosurePtr c;
    unsigned char raw[sizeof(StringPtr)];
    Payload() : raw{} {}  // all bytes set: no reads of indeterminate memory in moves
    ~Payload() {}
  };
  const Value& Check(Type t) const {
    if (type_ != t) [[unlikely]]
      throw std::bad_variant_access();
    return *this;
  }
  // Copies (o a const lvalue) or moves (o an rvalue, left undef) o's payload in.
  // Precondition: this value holds nothing to release (just constructed or released) and
  // `type_` is already o's.
  template <typename V>
  void Take(V&& o) {
    switch (o.type_) {
      case Type::kUndef:
        break;
      case Type::kBool:
        u_.b = o.u_.b;
        break;
      case Type::kNumber:
        u_.d = o.u_.d;
        break;
      case Type::kString:
        new (&u_.s) StringPtr(std::forward<V>(o).u_.s);
        break;
      case Type::kVector:
        new (&u_.v) VectorPtr(std::forward<V>(o).u_.v);
        break;
      case Type::kRange:
        new (&u_.r) RangePtr(std::forward<V>(o).u_.r);
        break;
      case Type::kFunction:
        new (&u_.c) ClosurePtr(std::forward<V>(o).u_.c);
        break;
    }
    if constexpr (!std::is_lvalue_reference_v<V>) o.Release();
  }
  void CopyFrom(const Value& o) {
    if (o.type_ <= Type::kNumber) {
      std::memcpy(u_.raw, o.u_.raw, sizeof u_.raw);
    } else {
      Take(o);
    }
  }
  // A move relocates the payload's bytes: libstdc++'s shared_ptr is two plain pointers with
  // no pointer into itself, so the bytes moved and the source forgotten are a valid move, and
  // a move costs no switch over the types.
  void MoveFrom(Value& o) noexcept {
    std::memcpy(u_.raw, o.u_.raw, sizeof u_.raw);
    o.type_ = Type::kUndef;
  }
  // Destroys the payload; leaves undef.
  void Release() noexcept {
    const Type t = type_;
    type_ = Type::kUndef;
    switch (t) {
      case Type::kString:
        u_.s.~StringPtr();
        break;
      case Type::kVector:
        u_.v.~VectorPtr();
        break;
      case Type::kRange:
        u_.r.~RangePtr();
        break;
      case Type::kFunction:
        u_.c.~ClosurePtr();
        break;
      default:
        break;
    }
  }
  // Sets a pointer payload (precondition: undef).
  template <typename Ptr>
  void Emplace(Type t, Ptr p);
  Type type_ = Type::kUndef;
  Payload u_;
  static_assert(sizeof(Payload) == sizeof(StringPtr));
  friend struct VectorDeleter;  // frees deeply nested vectors without recursion
};

/// The text OpenSCAD prints for a function literal, "function(x) x + 1" (parameters with
/// their defaults, then the body). Defined by the evaluator, which owns Closure and the AST
/// printer.
std::string ToString(const Closure& f);

/// A number as OpenSCAD's echo() and str() print it (development branch): shortest form that
/// round-trips at OpenSCAD's precision, e.g. 3.14159, 1e+06, 0.333333, -0, inf, nan.
std::string FormatNumber(double v);

/// Binary operators. && and || are evaluated by the evaluator (they short-circuit).
enum class BinaryOp : std::uint8_t {
  kAdd,
  kSub,
  kMul,
  kDiv,
  kMod,
  kPow,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kEqual,
  kNotEqual,
  kBitAnd,
  kBitOr,
  kBitXor,
  kShiftLeft,
  kShiftRight,
};
enum class UnaryOp : std::uint8_t { kNegate, kPlus, kNot, kBitNot };

/// OpenSCAD's spelling of the operator in messages ("+", "<=", "<<", ...).
const char* ToString(BinaryOp op);
const char* ToString(UnaryOp op);

/// The outcome of an operator: the value, and whether OpenSCAD warns
/// "undefined operation (bool * bool)" (the value is then undef).
struct OpResult {
  Value value;
  bool undefinedOperation = false;
  /// When undefinedOperation: OpenSCAD's warning text, e.g. "undefined operation (bool *
  /// bool)", "vector*vector requires matching lengths (3 != 2)", "negative shift".
  std::string warning;
};

/// Applies an operator with OpenSCAD's semantics: numbers, vector +/- vector elementwise,
/// vector * number, matrix * vector, vector * matrix, matrix * matrix, dot product, string and
/// vector comparison, bitwise operators on integers, ...
OpResult ApplyBinary(BinaryOp op, const Value& a, const Value& b);
OpResult ApplyUnary(UnaryOp op, const Value& a);

/// a[i] as OpenSCAD does for vectors, strings (one UTF-8 character) and ranges; undef when
/// out of range or of a wrong type (`warn` is set when OpenSCAD warns).
Value Index(const Value& container, const Value& index, bool* warn = nullptr);
/// v.x / v.y / v.z / v.w and the development branch's multi-letter swizzles (v.xy, v.zyx);
/// undef when not applicable.
Value Member(const Value& v, std::string_view name);

}  // namespace coons::io::scad
