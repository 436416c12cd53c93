// base: errors as values. A stage returns Expected<T>; the caller must look at it. Nothing in
// lib/ throws across a stage boundary or calls exit().
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace rs {

// An error that has no source location (file I/O, a corrupt scene file, ...). `code` is
// RayStorm's error number where one exists, otherwise 0.
struct Error {
    std::string message;
    int code = 0;
};

template <class T> class [[nodiscard]] Expected {
  public:
    Expected(T value) : value_(std::move(value)) {}
    Expected(Error error) : value_(std::move(error)) {}

    explicit operator bool() const { return value_.index() == 0; }
    bool ok() const { return value_.index() == 0; }

    T& operator*() { return std::get<0>(value_); }
    const T& operator*() const { return std::get<0>(value_); }
    T* operator->() { return &std::get<0>(value_); }
    const T* operator->() const { return &std::get<0>(value_); }
    T& value() { return std::get<0>(value_); }
    const T& value() const { return std::get<0>(value_); }

    const Error& error() const {
        assert(!ok());
        return std::get<1>(value_);
    }

  private:
    std::variant<T, Error> value_;
};

// Expected<void>: success or an Error.
template <> class [[nodiscard]] Expected<void> {
  public:
    Expected() = default;
    Expected(Error error) : error_(std::move(error)), failed_(true) {}

    explicit operator bool() const { return !failed_; }
    bool ok() const { return !failed_; }
    const Error& error() const {
        assert(failed_);
        return error_;
    }

  private:
    Error error_;
    bool failed_ = false;
};

inline Error makeError(std::string message, int code = 0) {
    return Error{std::move(message), code};
}

} // namespace rs
