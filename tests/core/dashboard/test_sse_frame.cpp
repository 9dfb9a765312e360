// SSE framing: one data line per payload line, named events, ids, comments.
#include <gtest/gtest.h>

#include "core/dashboard/sse_frame.hpp"

using covernet::core::sse_comment;
using covernet::core::sse_frame;
using covernet::core::sse_retry;

TEST(SseFrame, UnnamedMessageIsDataLinesThenBlankLine) {
  EXPECT_EQ(sse_frame(R"({"a":1})"), "data: {\"a\":1}\n\n");
}

TEST(SseFrame, NamedEventWithIdPutsEventAndIdFirst) {
  EXPECT_EQ(sse_frame("x", "snapshot", 42), "event: snapshot\nid: 42\ndata: x\n\n");
}

TEST(SseFrame, EveryLineOfThePayloadGetsItsOwnDataField) {
  EXPECT_EQ(sse_frame("one\ntwo\r\nthree\rfour"), "data: one\ndata: two\ndata: three\ndata: four\n\n");
}

TEST(SseFrame, ANewlineInTheEventNameCannotStartAnotherField) {
  EXPECT_EQ(sse_frame("x", "bad\ndata: injected"), "event: bad data: injected\ndata: x\n\n");
}

TEST(SseFrame, CommentAndRetry) {
  EXPECT_EQ(sse_comment("keep-alive"), ": keep-alive\n\n");
  EXPECT_EQ(sse_retry(1000), "retry: 1000\n\n");
}
