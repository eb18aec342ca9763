#pragma once
/// The generated PubSubTypes catch only fastcdr's NotEnoughMemoryException in deserialize(); bytes from the
/// wire can also raise BadParamException (a bad encapsulation, a bound exceeded) or std::bad_alloc /
/// std::length_error (a huge sequence length), which would escape from DataReader::take into the
/// participant and end the run (found by tests/fuzz/wire_sample_fuzzer). This wrapper turns every one of them
/// into `false`, which Fast DDS treats as an undecodable sample (dropped) and deserialize() (endpoints.h)
/// reports as DdsError.
#include <new>
#include <stdexcept>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/topic/TopicDataType.hpp>

namespace terrlab::dds {

template <class Generated>
class GuardedPubSubType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    } catch (const std::bad_alloc&) {
      return false;
    } catch (const std::length_error&) {
      return false;
    }
  }
};

}  // namespace terrlab::dds
