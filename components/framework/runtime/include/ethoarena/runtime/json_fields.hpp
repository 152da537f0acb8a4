#pragma once
/// @file
/// Both directions between an idlc-generated C struct and JSON from one list of its fields.
/// `JsonFields<T>` names each field once — its JSON key, its member and how it is shown — and
/// gives the printer `ethoarena topic echo` uses (`to_json`) and the strict reader
/// `ethoarena topic pub` uses (`from_json`): an object with exactly the printed keys, each of the
/// printed JSON type and in range, so that json → sample → json gives the input back.
///
///   JsonFields<Pose>{}.value("id", &Pose::id).value("x", &Pose::x).names("kind", &Pose::kind,
///   {"dog", "human", "toy"});
///
/// Errors are Error (parse) naming the field as a path (`field 'after.dog.body.x': expected a
/// number, got a string`). Strings and sequences are allocated with dds_alloc, so a sample filled
/// here — also one a conversion threw out of half way — is released with dds_sample_free.

#include <dds/dds.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace ethoarena::runtime {

/// Throws Error (parse) "field 'PATH': WHAT" ("sample: WHAT" for the top level).
[[noreturn]] void json_field_error(const std::string& path, const std::string& what);
/// "a string", "a number (1.5)", "an object", … for error messages.
[[nodiscard]] std::string json_kind(const nlohmann::json& j);
/// "a.b", "a[3]" (PATH empty: KEY alone).
[[nodiscard]] std::string json_path(const std::string& path, std::string_view key);

/// Leaf conversions of one member: bool, integers (range-checked), floating point, bounded strings
/// (`char[N]`, at most N-1 bytes, no NUL) and unbounded ones (`char*`).
namespace json_leaf {

template <class M>
[[nodiscard]] nlohmann::json to(const M& v) {
  if constexpr (std::is_array_v<M>) {
    return std::string(v, ::strnlen(v, std::extent_v<M>));
  } else if constexpr (std::is_same_v<M, char*>) {
    return v != nullptr ? std::string(v) : std::string();
  } else if constexpr (std::is_same_v<M, std::uint8_t>) {
    return static_cast<unsigned>(v);  // a number, not a character
  } else {
    return v;
  }
}

template <class M>
void from(const nlohmann::json& j, M& v, const std::string& path) {
  if constexpr (std::is_same_v<M, bool>) {
    if (!j.is_boolean()) json_field_error(path, "expected true or false, got " + json_kind(j));
    v = j.get<bool>();
  } else if constexpr (std::is_integral_v<M>) {
    const auto range = [&] {
      return "expected an integer in [" + std::to_string(std::numeric_limits<M>::min()) + ", " +
             std::to_string(std::numeric_limits<M>::max()) + "], got " + json_kind(j);
    };
    if (!j.is_number_integer()) json_field_error(path, range());
    if (j.is_number_unsigned()) {
      const auto u = j.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(std::numeric_limits<M>::max()))
        json_field_error(path, range());
      v = static_cast<M>(u);
    } else {
      const auto s = j.get<std::int64_t>();
      if (s < static_cast<std::int64_t>(std::numeric_limits<M>::min()) ||
          (s > 0 && static_cast<std::uint64_t>(s) >
                        static_cast<std::uint64_t>(std::numeric_limits<M>::max())))
        json_field_error(path, range());
      v = static_cast<M>(s);
    }
  } else if constexpr (std::is_floating_point_v<M>) {
    if (!j.is_number()) json_field_error(path, "expected a number, got " + json_kind(j));
    v = j.get<M>();
  } else if constexpr (std::is_array_v<M>) {
    static_assert(std::is_same_v<std::remove_extent_t<M>, char>, "bounded strings only");
    if (!j.is_string()) json_field_error(path, "expected a string, got " + json_kind(j));
    const auto& s = j.get_ref<const std::string&>();
    if (s.size() >= std::extent_v<M>)
      json_field_error(path, "expected a string of at most " +
                                 std::to_string(std::extent_v<M> - 1) + " bytes, got " +
                                 std::to_string(s.size()));
    if (s.find('\0') != std::string::npos) json_field_error(path, "a string may not hold NUL");
    std::memset(v, 0, std::extent_v<M>);
    std::memcpy(v, s.data(), s.size());
  } else if constexpr (std::is_same_v<M, char*>) {
    if (!j.is_string()) json_field_error(path, "expected a string, got " + json_kind(j));
    const auto& s = j.get_ref<const std::string&>();
    if (s.find('\0') != std::string::npos) json_field_error(path, "a string may not hold NUL");
    dds_free(v);
    v = dds_string_dup(s.c_str());
  } else {
    static_assert(sizeof(M) == 0, "no JSON leaf conversion for this member type");
  }
}

}  // namespace json_leaf

/// The fields of T in JSON: printer and strict reader from one list.
template <class T>
class JsonFields {
 public:
  using ToFn = std::function<nlohmann::json(const T&)>;
  /// Reads the field's JSON value into the sample; `path` names the field in errors.
  using FromFn = std::function<void(const nlohmann::json&, T&, const std::string& path)>;
  /// For an optional field: whether the sample holds it (printed only then; may be absent in JSON).
  using PresentFn = std::function<bool(const T&)>;

  /// Any field: how it is printed and read.
  JsonFields& custom(std::string key, ToFn to, FromFn from, PresentFn present = {}) {
    fields_.push_back({std::move(key), std::move(to), std::move(from), std::move(present)});
    return *this;
  }

  /// A leaf member (number, bool, string).
  template <class M>
  JsonFields& value(std::string key, M T::*member) {
    return custom(
        std::move(key), [member](const T& s) { return json_leaf::to(s.*member); },
        [member](const nlohmann::json& j, T& s, const std::string& p) {
          json_leaf::from(j, s.*member, p);
        });
  }

  /// An integer or IDL enum member shown by name: names[i] is the name of value i (a value without
  /// a name is printed as its number). Read from a name or a number below names.size().
  template <class M>
  JsonFields& names(std::string key, M T::*member, std::vector<std::string> names) {
    auto shared = std::make_shared<const std::vector<std::string>>(std::move(names));
    return custom(
        std::move(key),
        [member, shared](const T& s) -> nlohmann::json {
          const auto i = static_cast<std::uint64_t>(s.*member);
          if (i < shared->size()) return (*shared)[i];
          return i;
        },
        [member, shared](const nlohmann::json& j, T& s, const std::string& p) {
          std::size_t index = shared->size();
          if (j.is_string()) {
            for (std::size_t i = 0; i < shared->size(); ++i) {
              if ((*shared)[i] == j.get_ref<const std::string&>()) index = i;
            }
          } else if (j.is_number_integer() && j.get<std::int64_t>() >= 0 &&
                     j.get<std::uint64_t>() < shared->size()) {
            index = j.get<std::size_t>();
          }
          if (index == shared->size()) {
            std::string list;
            for (const auto& n : *shared)
              list += (list.empty() ? "" : ", ") + n;
            json_field_error(p, "expected one of " + list + " (or its number 0.." +
                                    std::to_string(shared->size() - 1) + "), got " + json_kind(j));
          }
          s.*member = static_cast<M>(index);
        });
  }

  /// A nested struct member with its own fields.
  template <class S>
  JsonFields& nested(std::string key, S T::*member, JsonFields<S> sub) {
    auto shared = std::make_shared<const JsonFields<S>>(std::move(sub));
    return custom(
        std::move(key), [member, shared](const T& s) { return shared->to_json(s.*member); },
        [member, shared](const nlohmann::json& j, T& s, const std::string& p) {
          shared->from_json(j, s.*member, p);
        });
  }

  /// A nested struct member present only when `flag` is set (`has_after` / `after`): printed only
  /// then; reading it sets the flag, its absence clears it.
  template <class S>
  JsonFields& optional(std::string key, bool T::*flag, S T::*member, JsonFields<S> sub) {
    auto shared = std::make_shared<const JsonFields<S>>(std::move(sub));
    return custom(
        std::move(key), [member, shared](const T& s) { return shared->to_json(s.*member); },
        [flag, member, shared](const nlohmann::json& j, T& s, const std::string& p) {
          shared->from_json(j, s.*member, p);
          s.*flag = true;
        },
        [flag](const T& s) { return s.*flag; });
  }

  /// A bounded sequence of leaves (numbers, bounded strings) as a JSON array of at most `bound`.
  template <class Seq>
  JsonFields& sequence(std::string key, Seq T::*member, std::uint32_t bound) {
    using E = std::remove_pointer_t<decltype(Seq{}._buffer)>;
    return sequence_of<Seq, E>(
        std::move(key), member, bound, [](const E& e) { return json_leaf::to(e); },
        [](const nlohmann::json& j, E& e, const std::string& p) { json_leaf::from(j, e, p); });
  }
  /// A bounded sequence of structs with their own fields.
  template <class Seq, class E>
  JsonFields& sequence(std::string key, Seq T::*member, std::uint32_t bound,
                       JsonFields<E> element) {
    auto shared = std::make_shared<const JsonFields<E>>(std::move(element));
    return sequence_of<Seq, E>(
        std::move(key), member, bound, [shared](const E& e) { return shared->to_json(e); },
        [shared](const nlohmann::json& j, E& e, const std::string& p) {
          shared->from_json(j, e, p);
        });
  }

  /// An octet sequence shown as its length (`"bytes": 1024`); read, it is that many zero bytes
  /// (at most `bound`): payloads of images and padding are not typed in by hand.
  template <class Seq>
  JsonFields& byte_count(std::string key, Seq T::*member, std::uint32_t bound) {
    return custom(
        std::move(key), [member](const T& s) { return (s.*member)._length; },
        [member, bound](const nlohmann::json& j, T& s, const std::string& p) {
          std::uint32_t n = 0;
          json_leaf::from(j, n, p);
          if (n > bound)
            json_field_error(p, "expected at most " + std::to_string(bound) + " bytes, got " +
                                    std::to_string(n));
          allocate(s.*member, n);
        });
  }

  [[nodiscard]] nlohmann::json to_json(const T& sample) const {
    nlohmann::json out = nlohmann::json::object();
    for (const Field& f : fields_) {
      if (f.present && !f.present(sample)) continue;
      out[f.key] = f.to(sample);
    }
    return out;
  }

  /// Strict: an object holding every (non-optional) field and no other key.
  void from_json(const nlohmann::json& j, T& sample, const std::string& path = {}) const {
    if (!j.is_object()) json_field_error(path, "expected an object, got " + json_kind(j));
    for (const auto& item : j.items()) {
      bool known = false;
      for (const Field& f : fields_)
        known = known || f.key == item.key();
      if (!known)
        json_field_error(json_path(path, item.key()), "unknown field (known: " + key_list() + ")");
    }
    for (const Field& f : fields_) {
      const auto it = j.find(f.key);
      if (it == j.end()) {
        if (f.present) continue;
        json_field_error(json_path(path, f.key),
                         "missing (every field is required: " + key_list() + ")");
      }
      f.from(*it, sample, json_path(path, f.key));
    }
  }

  [[nodiscard]] std::size_t size() const noexcept { return fields_.size(); }

 private:
  struct Field {
    std::string key;
    ToFn to;
    FromFn from;
    PresentFn present;
  };

  template <class Seq>
  static void allocate(Seq& seq, std::uint32_t n) {
    using E = std::remove_pointer_t<decltype(seq._buffer)>;
    if (seq._release) dds_free(seq._buffer);
    seq._buffer = nullptr;
    seq._length = seq._maximum = 0;
    seq._release = false;
    if (n == 0) return;
    void* raw = dds_alloc(sizeof(E) * n);
    std::memset(raw, 0, sizeof(E) * n);
    seq._buffer = static_cast<decltype(seq._buffer)>(raw);
    seq._length = seq._maximum = n;
    seq._release = true;
  }

  template <class Seq, class E>
  JsonFields& sequence_of(std::string key, Seq T::*member, std::uint32_t bound,
                          std::function<nlohmann::json(const E&)> to,
                          std::function<void(const nlohmann::json&, E&, const std::string&)> from) {
    return custom(
        std::move(key),
        [member, to](const T& s) {
          nlohmann::json out = nlohmann::json::array();
          for (std::uint32_t i = 0; i < (s.*member)._length; ++i)
            out.push_back(to((s.*member)._buffer[i]));
          return out;
        },
        [member, bound, from](const nlohmann::json& j, T& s, const std::string& p) {
          if (!j.is_array()) json_field_error(p, "expected an array, got " + json_kind(j));
          if (j.size() > bound)
            json_field_error(p, "expected at most " + std::to_string(bound) + " elements, got " +
                                    std::to_string(j.size()));
          allocate(s.*member, static_cast<std::uint32_t>(j.size()));
          for (std::size_t i = 0; i < j.size(); ++i)
            from(j[i], (s.*member)._buffer[i], p + "[" + std::to_string(i) + "]");
        });
  }

  [[nodiscard]] std::string key_list() const {
    std::string out;
    for (const Field& f : fields_)
      out += (out.empty() ? "" : ", ") + f.key;
    return out;
  }

  std::vector<Field> fields_;
};

/// Parses the JSON text of a sample given by a user (`topic pub`), bounded: at most `max_bytes`
/// of text and `max_depth` levels of nesting. Error (parse) "WHERE: …" otherwise.
[[nodiscard]] nlohmann::json parse_bounded_json(std::string_view text, const std::string& where,
                                                std::size_t max_bytes = std::size_t{1} << 20,
                                                int max_depth = 32);

}  // namespace ethoarena::runtime
