#include "fs/viz/plot_table.h"

#include <gtest/gtest.h>

namespace fs::viz {
namespace {

constexpr const char* kTable =
    "activation,hidden,mse,mse_std\n"
    "tanh,8,0.4,0.03\n"
    "tanh,2,0.9,0.05\n"
    "logistic,2,1.0,0.04\n"
    "tanh,4,0.5,0.04\n"
    "logistic,8,0.45,0.02\n";

TEST(PlotTable, GroupsSeriesAndSortsByX) {
  PlotTableSpec spec;
  spec.x = "hidden";
  spec.ys = {"mse"};
  spec.err = "mse_std";
  spec.group = "activation";
  auto plot = plot_csv_table(kTable, spec);
  ASSERT_TRUE(plot.ok()) << plot.error().message;
  ASSERT_EQ(plot->series().size(), 2u);
  const PlotSeries& tanh = plot->series()[0];
  EXPECT_EQ(tanh.name, "tanh");
  EXPECT_EQ(tanh.xs, (std::vector<double>{2, 4, 8}));
  EXPECT_EQ(tanh.ys, (std::vector<double>{0.9, 0.5, 0.4}));
  EXPECT_EQ(tanh.errors, (std::vector<double>{0.05, 0.04, 0.03}));
  EXPECT_EQ(plot->series()[1].name, "logistic");
  EXPECT_FALSE(plot->render().empty());
}

TEST(PlotTable, OneSeriesPerYColumn) {
  PlotTableSpec spec;
  spec.x = "hidden";
  spec.ys = {"mse", "mse_std"};
  auto plot = plot_csv_table(kTable, spec);
  ASSERT_TRUE(plot.ok()) << plot.error().message;
  ASSERT_EQ(plot->series().size(), 2u);
  EXPECT_EQ(plot->series()[1].name, "mse_std");
  EXPECT_EQ(plot->series()[1].xs.size(), 5u);
}

TEST(PlotTable, ErrorsNameLineAndColumn) {
  PlotTableSpec spec;
  spec.x = "hidden";
  spec.ys = {"mse"};
  EXPECT_NE(plot_csv_table("a,b\n1,2\n", spec).error().message.find("no column 'mse'"), std::string::npos);
  auto bad = plot_csv_table("hidden,mse\n2,0.5\n4,\n", spec);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("line 3: expected a finite number for mse"), std::string::npos)
      << bad.error().message;
  spec.ys.push_back("hidden");
  spec.group.emplace(1, 'x');
  EXPECT_FALSE(plot_csv_table(kTable, spec).ok());
  spec.ys.clear();
  EXPECT_FALSE(plot_csv_table(kTable, spec).ok());
}

}  // namespace
}  // namespace fs::viz
