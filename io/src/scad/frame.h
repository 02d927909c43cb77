#pragma once
// The evaluator's scopes (private to io): frames of variables, counted by FrameRef and
// recycled by a FramePool.
//
// A frame is shared by the frames nested in it (their lexical parent), by closures that
// captured it and by the children of a module call. The evaluation runs on one thread, so the
// count is a plain integer: a std::shared_ptr would pay an atomic operation for each copy and
// each release, a third of the time of a small function call.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

#include "ast.h"
#include "value.h"

namespace coons::io::scad {

struct Frame;
struct ChildrenInfo;

/// A counted reference to a frame (null or one reference).
class FrameRef {
 public:
  FrameRef() noexcept = default;
  FrameRef(std::nullptr_t) noexcept {}  // NOLINT: as a null shared_ptr
  /// Takes a new reference to `f` (may be null).
  explicit FrameRef(Frame* f) noexcept;
  FrameRef(const FrameRef& o) noexcept;
  FrameRef(FrameRef&& o) noexcept : p_(std::exchange(o.p_, nullptr)) {}
  FrameRef& operator=(const FrameRef& o) noexcept {
    FrameRef copy(o);
    swap(copy);
    return *this;
  }
  FrameRef& operator=(FrameRef&& o) noexcept {
    FrameRef moved(std::move(o));
    swap(moved);
    return *this;
  }
  ~FrameRef();
  void reset() noexcept { FrameRef().swap(*this); }
  void swap(FrameRef& o) noexcept { std::swap(p_, o.p_); }
  Frame* get() const noexcept { return p_; }
  Frame* operator->() const noexcept { return p_; }
  Frame& operator*() const noexcept { return *p_; }
  explicit operator bool() const noexcept { return p_ != nullptr; }
  /// The number of references to the frame (0 for null).
  std::uint32_t use_count() const noexcept;
  friend bool operator==(const FrameRef& a, const FrameRef& b) { return a.p_ == b.p_; }

 private:
  Frame* p_ = nullptr;
};
using FramePtr = FrameRef;

/// A scope's variables: a few inline (most scopes have one to four), more on the heap. Only
/// the entries in use are constructed, so that an empty frame costs no work. Not movable
/// (begin() may point into the object).
class SmallVars {
 public:
  using Entry = std::pair<Sym, Value>;
  SmallVars() noexcept {}
  SmallVars(const SmallVars&) = delete;
  SmallVars& operator=(const SmallVars&) = delete;
  ~SmallVars() { Clear(); }
  Entry* begin() { return data_; }
  Entry* end() { return data_ + size_; }
  const Entry* begin() const { return data_; }
  const Entry* end() const { return data_ + size_; }
  std::size_t size() const { return size_; }
  Entry& operator[](std::size_t i) { return data_[i]; }
  void reserve(std::size_t) {}
  void emplace_back(Sym s, Value v) {
    if (data_ == Inline() && size_ < kInline) [[likely]] {
      new (data_ + size_) Entry(s, std::move(v));
      ++size_;
      return;
    }
    EmplaceBackSlow(s, std::move(v));
  }
  /// Destroys the variables (their values may release other frames).
  void Clear() noexcept {
    if (data_ == Inline()) {
      const std::size_t n = size_;
      size_ = 0;
      // Last first, as an array dies: a scope's later values (often smaller, derived from
      // earlier ones) go before the earlier ones, which keeps the peak of the teardown low.
      for (std::size_t i = n; i-- > 0;) data_[i].~Entry();
      return;
    }
    std::vector<Entry> dying;
    dying.swap(heap_);
    data_ = Inline();
    size_ = 0;
  }

 private:
  // Past the inline entries: the variables move to the heap.
  [[gnu::noinline]] void EmplaceBackSlow(Sym s, Value v) {
    if (data_ == Inline()) {
      heap_.reserve(kInline * 2);
      for (std::size_t i = 0; i < size_; ++i) {
        heap_.push_back(std::move(data_[i]));
        data_[i].~Entry();
      }
    }
    heap_.emplace_back(s, std::move(v));
    data_ = heap_.data();
    ++size_;
  }
  static constexpr std::size_t kInline = 4;
  Entry* Inline() { return reinterpret_cast<Entry*>(storage_); }
  alignas(Entry) unsigned char storage_[sizeof(Entry) * kInline];
  Entry* data_ = reinterpret_cast<Entry*>(storage_);
  std::vector<Entry> heap_;
  std::size_t size_ = 0;
};

/// Recycles the memory of frames, so that a call costs no trip to malloc. One per
/// evaluation; outlives every frame it gave.
class FramePool {
 public:
  FramePool() = default;
  FramePool(const FramePool&) = delete;
  FramePool& operator=(const FramePool&) = delete;
  ~FramePool() {
    for (void* p : blocks_) ::operator delete(p);
  }
  void* Get() {
    if (!free_) Refill();
    Node* n = free_;
    free_ = n->next;
    return n;
  }
  void Put(void* p) {
    Node* n = static_cast<Node*>(p);
    n->next = free_;
    free_ = n;
  }

 private:
  struct Node {
    Node* next;
  };
  void Refill();
  Node* free_ = nullptr;
  std::vector<void*> blocks_;
};

struct Frame {
  FrameRef lexParent;
  Frame* dynParent = nullptr;
  const Block* block = nullptr;  ///< definitions visible here
  const ChildrenInfo* children = nullptr;
  SmallVars vars;
  FramePool* pool = nullptr;
  std::uint32_t refs = 0;
  /// A closure captured the frame: when its last reference goes, its contents are released
  /// but its memory stays (until the pool goes), so that the evaluator's list of captured
  /// frames can still see that it is `released` (see ~Evaluator).
  bool captured = false;
  bool released = false;

  const Value* FindLocal(Sym s) const {
    for (const auto& [k, v] : vars) {
      if (k == s) return &v;
    }
    return nullptr;
  }
  void Set(Sym s, Value v) {
    for (auto& [k, old] : vars) {
      if (k == s) {
        old = std::move(v);
        return;
      }
    }
    vars.emplace_back(s, std::move(v));
  }
  /// Called when the last reference goes.
  [[gnu::noinline]] void Drop() noexcept {
    if (captured) {
      vars.Clear();
      lexParent.reset();
      released = true;
      return;
    }
    FramePool* p = pool;
    this->~Frame();
    p->Put(this);
  }
};

inline void FramePool::Refill() {
  constexpr std::size_t kPerBlock = 256;
  constexpr std::size_t kStride = (std::max(sizeof(Frame), sizeof(Node)) + 15) / 16 * 16;
  char* block = static_cast<char*>(::operator new(kStride* kPerBlock));
  blocks_.push_back(block);
  for (std::size_t i = 0; i < kPerBlock; ++i) {
    Node* n = reinterpret_cast<Node*>(block + i * kStride);
    n->next = free_;
    free_ = n;
  }
}

/// A new empty frame from `pool`, with one reference.
inline FrameRef MakeFrame(FramePool& pool) {
  Frame* f = new (pool.Get()) Frame;  // not Frame(): no zeroing of the inline storage
  f->pool = &pool;
  return FrameRef(f);
}

inline FrameRef::FrameRef(Frame* f) noexcept : p_(f) {
  if (p_) ++p_->refs;
}
inline FrameRef::FrameRef(const FrameRef& o) noexcept : p_(o.p_) {
  if (p_) ++p_->refs;
}
inline FrameRef::~FrameRef() {
  if (p_ && --p_->refs == 0) p_->Drop();
}
inline std::uint32_t FrameRef::use_count() const noexcept { return p_ ? p_->refs : 0; }

}  // namespace coons::io::scad
