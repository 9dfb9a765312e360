#include "dds/state_writer.hpp"

#include "covernet.h"
#include "dds/qos.hpp"
#include "dds/typed_writer.hpp"

namespace covernet::dds {

template <class Msg>
struct StateWriter<Msg>::Impl {
  Impl(const Participant& p, std::string_view topic) : writer(p, topic, state()) {}
  Writer<Msg> writer;
};

template <class Msg>
StateWriter<Msg>::StateWriter(const Participant& participant, std::string_view topic)
    : impl_(std::make_unique<Impl>(participant, topic)) {}

template <class Msg>
StateWriter<Msg>::~StateWriter() = default;

template <class Msg>
void StateWriter<Msg>::write(const Msg& sample) {
  impl_->writer.write(sample);
}

template class StateWriter<msg::MscrStatus>;
template class StateWriter<msg::CoverageStatus>;

}  // namespace covernet::dds
