#include "common/json_writer.h"

#include <gtest/gtest.h>

namespace kitchensim {
namespace {

TEST(JsonWriterTest, WritesNestedDocumentsDeterministically) {
  JsonWriter w;
  w.BeginObject().Key("name").String("a\"b").Key("n").Number(0.5).Key("list").BeginArray();
  w.Integer(1).Bool(true).Null().EndArray().Key("empty").BeginObject().EndObject().EndObject();
  EXPECT_EQ(w.str(),
            "{\n  \"name\": \"a\\\"b\",\n  \"n\": 0.5,\n  \"list\": [\n    1,\n    true,\n    "
            "null\n  ],\n  \"empty\": {}\n}\n");
}

}  // namespace
}  // namespace kitchensim
