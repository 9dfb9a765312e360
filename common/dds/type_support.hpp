#pragma once
// Maps each generated IDL type to its generated PubSubType, so code can say
// Writer<msg::Telemetry> instead of spelling the pair. A type missing here fails at
// compile time with a message pointing at this file.

#include <type_traits>

#include "covernet.h"
#include "covernetPubSubTypes.h"

namespace covernet::dds {

template <class T>
struct PubSubTypeOf {
  static_assert(!std::is_same_v<T, T>, "no PubSubType mapping for this type: add it in dds/type_support.hpp");
};

#define COVERNET_DDS_PUBSUB(T)                 \
  template <>                                  \
  struct PubSubTypeOf<covernet::msg::T> {      \
    using type = covernet::msg::T##PubSubType; \
  }

COVERNET_DDS_PUBSUB(Header);
COVERNET_DDS_PUBSUB(Telemetry);
COVERNET_DDS_PUBSUB(SensingReport);
COVERNET_DDS_PUBSUB(CameraObservation);
COVERNET_DDS_PUBSUB(ScatterCommand);
COVERNET_DDS_PUBSUB(DropReport);
COVERNET_DDS_PUBSUB(Bundle);
COVERNET_DDS_PUBSUB(CustodyAck);
COVERNET_DDS_PUBSUB(Envelope);
COVERNET_DDS_PUBSUB(ClockTick);
COVERNET_DDS_PUBSUB(StepDone);
COVERNET_DDS_PUBSUB(MscrStatus);
COVERNET_DDS_PUBSUB(CoverageStatus);
COVERNET_DDS_PUBSUB(LinkStatus);

#undef COVERNET_DDS_PUBSUB

template <class T>
using pubsub_type_t = typename PubSubTypeOf<T>::type;

}  // namespace covernet::dds
