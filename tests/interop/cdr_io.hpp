#pragma once
/// @file
/// A tiny archive over eprosima::fastcdr::Cdr, so that one `io(ar, value)` function per type both
/// serialises and deserialises it. Classic CDR (XCDR1) as DDS sends @final types: primitives
/// aligned to their size from the start of the payload (after the encapsulation header), strings as
/// uint32 length (with the terminating NUL) + bytes + NUL, sequences as uint32 count + elements.
/// Written against Fast CDR only: this test must not use ethoarena's generated code or Cyclone.

#include <fastcdr/Cdr.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace interop {

/// Serialises into a Cdr.
struct CdrOut {
  eprosima::fastcdr::Cdr& cdr;
  static constexpr bool kReading = false;
  template <class X>
  void operator()(X& x);
};

/// Deserialises from a Cdr (Fast CDR throws on a payload that ends early).
struct CdrIn {
  eprosima::fastcdr::Cdr& cdr;
  static constexpr bool kReading = true;
  template <class X>
  void operator()(X& x);
};

template <class T>
struct IsVector : std::false_type {};
template <class E>
struct IsVector<std::vector<E>> : std::true_type {};

template <class Ar, class X>
void io_value(Ar& ar, X& x) {
  if constexpr (std::is_enum_v<X>) {
    auto raw = static_cast<std::uint32_t>(x);  // IDL enums are 32-bit in XCDR1
    io_value(ar, raw);
    x = static_cast<X>(raw);
  } else if constexpr (std::is_arithmetic_v<X> || std::is_same_v<X, std::string>) {
    if constexpr (Ar::kReading)
      ar.cdr >> x;
    else
      ar.cdr << x;
  } else if constexpr (IsVector<X>::value) {
    auto n = static_cast<std::uint32_t>(x.size());
    io_value(ar, n);
    if constexpr (Ar::kReading) {
      if (n > 64u * 1024 * 1024) throw std::runtime_error("sequence length out of range");
      x.resize(n);
    }
    if constexpr (std::is_same_v<X, std::vector<std::uint8_t>>) {  // octets: one block
      if constexpr (Ar::kReading)
        ar.cdr.deserializeArray(x.data(), x.size());
      else
        ar.cdr.serializeArray(x.data(), x.size());
    } else {
      for (auto& e : x)
        io_value(ar, e);
    }
  } else {
    io(ar, x);  // a struct: its own io() (found by ADL)
  }
}

template <class X>
void CdrOut::operator()(X& x) {
  io_value(*this, x);
}
template <class X>
void CdrIn::operator()(X& x) {
  io_value(*this, x);
}

}  // namespace interop
