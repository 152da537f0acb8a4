#include "ethoarena/ispace_io/allow_list.hpp"

#include <algorithm>
#include <charconv>

#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_io/udp.hpp"

namespace ethoarena::ispace_io {
namespace {

std::uint32_t mask(int prefix) noexcept {
  return prefix == 0 ? 0U : ~std::uint32_t{0} << static_cast<unsigned>(32 - prefix);
}

}  // namespace

AddressRange AddressRange::parse(const std::string& text) {
  const auto slash = text.find('/');
  AddressRange range;
  try {
    range.address = parse_address(text.substr(0, slash));
  } catch (const Error&) {
    throw Error(ErrorCategory::kUsage,
                "--allow: expected ADDR[/PREFIX] with an IPv4 ADDR, got '" + text + "'");
  }
  if (slash != std::string::npos) {
    const char* first = text.data() + slash + 1;
    const char* last = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(first, last, range.prefix);
    if (first == last || ec != std::errc{} || ptr != last || range.prefix < 0 ||
        range.prefix > 32) {
      throw Error(ErrorCategory::kUsage,
                  "--allow: prefix must be a number 0..32 in '" + text + "'");
    }
  }
  if ((range.address & ~mask(range.prefix)) != 0) {
    throw Error(ErrorCategory::kUsage,
                "--allow: '" + text +
                    "' has address bits set below its prefix (did you "
                    "mean " +
                    AddressRange{range.address & mask(range.prefix), range.prefix}.str() + "?)");
  }
  return range;
}

bool AddressRange::contains(std::uint32_t candidate) const noexcept {
  return (candidate & mask(prefix)) == address;
}

std::string AddressRange::str() const {
  std::string text = Endpoint{.address = address, .port = 0}.str();
  text.resize(text.rfind(':'));
  return text + "/" + std::to_string(prefix);
}

AllowList AllowList::parse(const std::string& text) {
  std::vector<AddressRange> ranges;
  std::size_t begin = 0;
  while (begin <= text.size() && !text.empty()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    std::string item = text.substr(begin, end - begin);
    const auto first = item.find_first_not_of(' ');
    const auto last = item.find_last_not_of(' ');
    item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    if (item.empty()) throw Error(ErrorCategory::kUsage, "--allow: empty entry in '" + text + "'");
    ranges.push_back(AddressRange::parse(item));
    begin = end + 1;
  }
  return AllowList(std::move(ranges));
}

bool AllowList::allows(std::uint32_t address) const noexcept {
  return ranges_.empty() || std::any_of(ranges_.begin(), ranges_.end(),
                                        [&](const AddressRange& r) { return r.contains(address); });
}

std::string AllowList::str() const {
  if (ranges_.empty()) return "any";
  std::string text;
  for (const AddressRange& r : ranges_) {
    if (!text.empty()) text += ',';
    text += r.str();
  }
  return text;
}

}  // namespace ethoarena::ispace_io
