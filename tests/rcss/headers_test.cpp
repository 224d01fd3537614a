// Every public rcss header compiles on its own and together.
#include "fs/rcss/coach_command.h"
#include "fs/rcss/field.h"
#include "fs/rcss/player_command.h"
#include "fs/rcss/server_message.h"
#include "fs/rcss/wire_format.h"

#include <gtest/gtest.h>

TEST(RcssHeaders, FieldHas55Landmarks) {
  EXPECT_EQ(fs::rcss::kLandmarks.size(), 55u);
  EXPECT_EQ(fs::rcss::landmark_index("g r").value(), 8);
}
