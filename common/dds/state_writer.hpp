#pragma once
// StateWriter<Msg>: a Writer<Msg> with the state QoS (latest value, so a
// reader that joins late sees the current sample at once), for headers that
// must not see the generated types: there Msg need only be declared.
// state_writer.cpp instantiates it for each status message.

#include <memory>
#include <string_view>

namespace covernet::dds {

class Participant;

template <class Msg>
class StateWriter {
 public:
  StateWriter(const Participant& participant, std::string_view topic);
  ~StateWriter();
  StateWriter(const StateWriter&) = delete;
  StateWriter& operator=(const StateWriter&) = delete;

  // Throws DdsError if the sample could not be queued.
  void write(const Msg& sample);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covernet::dds
