#pragma once
/// @file
/// One Fast DDS TopicDataType for every hand-written struct of ethoarena_types.hpp /
/// ros2_types.hpp: serialises with the struct's io() in classic CDR (little endian, encapsulation
/// CDR_LE), and computes the instance handle of keyed types as the DDS specification does (the key
/// serialised big-endian, MD5 of it since our string keys may exceed 16 bytes).

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastrtps/utils/md5.h>

#include <cstring>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <string>
#include <type_traits>

#include "cdr_io.hpp"

namespace interop {

template <class T>
concept Keyed = requires(const T& t) {
  { t.key() } -> std::convertible_to<const std::string&>;
};

template <class T>
class CdrTopicType final : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// `max_size`: the largest serialised sample expected (payloads are allocated dynamically).
  explicit CdrTopicType(std::uint32_t max_size = 64 * 1024) {
    setName(T::kTypeName);
    m_typeSize = max_size + 4;  // + encapsulation header
    m_isGetKeyDefined = Keyed<T>;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    using eprosima::fastcdr::Cdr;
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    Cdr cdr(buffer, Cdr::LITTLE_ENDIANNESS, Cdr::DDS_CDR);
    payload->encapsulation = CDR_LE;
    try {
      cdr.serialize_encapsulation();
      CdrOut out{cdr};
      io_value(out, *static_cast<T*>(data));
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    payload->length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    using eprosima::fastcdr::Cdr;
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
    try {
      cdr.read_encapsulation();
      payload->encapsulation = cdr.endianness() == Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      CdrIn in{cdr};
      io_value(in, *static_cast<T*>(data));
    } catch (const eprosima::fastcdr::exception::Exception&) {
      ++decode_failures;
      return false;
    } catch (const std::exception&) {
      ++decode_failures;
      return false;
    }
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      using eprosima::fastcdr::Cdr;
      eprosima::fastcdr::FastBuffer buffer;  // grows as needed
      Cdr cdr(buffer, Cdr::LITTLE_ENDIANNESS, Cdr::DDS_CDR);
      cdr.serialize_encapsulation();
      CdrOut out{cdr};
      io_value(out, *static_cast<T*>(data));
      return static_cast<std::uint32_t>(cdr.getSerializedDataLength());
    };
  }

  void* createData() override { return new T(); }
  void deleteData(void* data) override { delete static_cast<T*>(data); }

  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool /*force_md5*/) override {
    if constexpr (Keyed<T>) {
      using eprosima::fastcdr::Cdr;
      eprosima::fastcdr::FastBuffer buffer;
      Cdr cdr(buffer, Cdr::BIG_ENDIANNESS, Cdr::CORBA_CDR);
      std::string key = static_cast<T*>(data)->key();
      cdr << key;
      MD5 md5;
      md5.init();
      md5.update(buffer.getBuffer(), static_cast<unsigned int>(cdr.getSerializedDataLength()));
      md5.finalize();
      for (int i = 0; i < 16; ++i)
        handle->value[i] = md5.digest[i];
      return true;
    } else {
      (void)data;
      (void)handle;
      return false;
    }
  }

  /// Samples that did not decode (counted, dropped).
  int decode_failures = 0;
};

}  // namespace interop
