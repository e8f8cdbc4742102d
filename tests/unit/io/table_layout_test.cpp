// Any delimited table through a layout: the JSON, the reader, and the guess inspect prints.
#include <papilio/io/table_layout.hpp>

#include <gtest/gtest.h>

#include <papilio/io/format_registry.hpp>
#include <papilio/io/layout_reader.hpp>

namespace papilio::io {
namespace {

const std::string k_table = "# exported by a lab script\n"
                            "t;T_x;T_y;T_z;RW_x;RW_y;RW_z;LW_x;LW_y;LW_z\n"
                            "0.00;1;2;3;4;5;6;7;8;9\n"
                            "0.01;1.1;2.1;3.1;-9999;-9999;-9999;7.1;8.1;9.1\n"
                            "0.02;1.2;2.2;3.2;4.2;5.2;6.2;7.2;8.2;9.2\n";

Expected<TableLayout> layout_of(const std::string& json) {
  return TableLayout::from_json(nlohmann::json::parse(json), "lab.json");
}

Expected<Capture> read_with(const TableLayout& layout, const std::string& text) {
  ParseContext context;
  context.source = "lab.txt";
  context.layout = layout;
  return parse_capture(*find_format("layout"), text, context);
}

TEST(TableLayout, ReadsTheDescribedColumnsInMetresYUp) {
  const auto layout = layout_of(R"({"delimiter": ";", "header_line": 2, "time_column": "t", "units": "m",
      "up_axis": "+y", "missing": ["-9999"], "comment": "#",
      "markers": [{"name": "thorax", "x": "T_x", "y": "T_y", "z": "T_z", "role": "thorax"},
                  {"name": "right", "x": 5, "y": 6, "z": 7},
                  {"name": "left", "x": "lw_x", "y": "LW_y", "z": "LW_z"}]})");
  ASSERT_TRUE(layout) << layout.error().message;
  const auto c = read_with(*layout, k_table);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 3u);
  EXPECT_EQ(c->n_frames(), 3u);
  EXPECT_NEAR(c->rate_hz(), 100.0, 1e-9);  // from the time column
  EXPECT_EQ(c->marker(0).role, Role::thorax);
  EXPECT_TRUE(c->is_missing(1, 1));        // -9999
  // (1, 2, 3) m, +Y up -> (1000, -3000, 2000) mm.
  EXPECT_DOUBLE_EQ(c->position(0, 0).y(), -3000.0);
  EXPECT_DOUBLE_EQ(c->position(0, 2).z(), 8000.0);
  EXPECT_EQ(c->metadata.at("up_axis"), "+y");
  EXPECT_EQ(c->metadata.at("units"), "m");
}

TEST(TableLayout, BadLayoutsAreUsageErrorsNamingTheKey) {
  const auto unknown = layout_of(R"({"delimeter": ",", "markers": []})");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, ErrorCode::usage);
  EXPECT_EQ(unknown.error().message, "lab.json: layout: unknown key 'delimeter'");
  EXPECT_FALSE(layout_of(R"({"units": "feet", "markers": [{"name": "a", "x": 1, "y": 2, "z": 3}]})"));
  EXPECT_FALSE(layout_of(R"({"up_axis": "up", "markers": [{"name": "a", "x": 1, "y": 2, "z": 3}]})"));
  EXPECT_FALSE(layout_of(R"({"markers": [{"name": "a", "x": 1, "y": 2}]})"));
  EXPECT_FALSE(layout_of(R"({"markers": []})"));
  const auto absent = read_with(*layout_of(R"({"delimiter": ";", "header_line": 2, "rate_hz": 100,
      "markers": [{"name": "a", "x": "A_x", "y": "A_y", "z": "A_z"}]})"), k_table);
  ASSERT_FALSE(absent);
  EXPECT_NE(absent.error().message.find("lab.txt: layout: no column 'A_x' in the header line (columns: 't', 'T_x'"),
            std::string::npos) << absent.error().message;
}

TEST(TableLayout, WithoutRateItAsksForOne) {
  const auto layout = layout_of(R"({"header_line": 0, "markers": [{"name": "a", "x": 1, "y": 2, "z": 3}]})");
  ASSERT_TRUE(layout);
  const auto c = read_with(*layout, "1,2,3\n4,5,6\n");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::usage);
  EXPECT_NE(c.error().message.find("give --rate"), std::string::npos);
}

TEST(TableLayout, GuessFindsDelimiterHeaderTimeAndMarkers) {
  const TableLayout guess = guess_layout(k_table);
  EXPECT_EQ(guess.delimiter, ";");
  EXPECT_EQ(guess.header_line, 2u);
  EXPECT_EQ(guess.first_data_line, 3u);
  ASSERT_TRUE(guess.time_column);
  EXPECT_EQ(guess.time_column->name, "t");
  ASSERT_EQ(guess.markers.size(), 3u);
  EXPECT_EQ(guess.markers[1].name, "RW");
  EXPECT_EQ(guess.markers[1].z.name, "RW_z");
  EXPECT_FALSE(guess.notes.empty());
  // The guess, written as JSON and read back, reads the table (the -9999 cells are numbers to it).
  const auto back = TableLayout::from_json(nlohmann::json::parse(guess.to_json().dump()), "guess.json");
  ASSERT_TRUE(back) << back.error().message;
  const auto c = read_with(*back, k_table);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 3u);
  EXPECT_DOUBLE_EQ(c->position(2, 0).x(), 1.2);
}

TEST(TableLayout, GuessWithoutHeaderTakesTriples) {
  const TableLayout guess = guess_layout("1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n");
  EXPECT_EQ(guess.delimiter, "whitespace");
  EXPECT_EQ(guess.header_line, 0u);
  ASSERT_EQ(guess.markers.size(), 3u);
  EXPECT_EQ(guess.markers[2].x.number, 7u);
  EXPECT_FALSE(guess.time_column);
}

TEST(FrameConversion, EveryUpAxisTurnsOntoZWithoutAReflection) {
  const std::pair<UpAxis, Eigen::Vector3d> cases[] = {
      {UpAxis::pos_x, {1, 0, 0}}, {UpAxis::neg_x, {-1, 0, 0}}, {UpAxis::pos_y, {0, 1, 0}},
      {UpAxis::neg_y, {0, -1, 0}}, {UpAxis::pos_z, {0, 0, 1}}, {UpAxis::neg_z, {0, 0, -1}}};
  for (const auto& [axis, up] : cases) {
    EXPECT_EQ(to_z_up(axis, up), Eigen::Vector3d(0, 0, 1)) << to_string(axis);
    Eigen::Matrix3d r;
    for (int k = 0; k < 3; ++k) r.col(k) = to_z_up(axis, Eigen::Vector3d::Unit(k));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12) << to_string(axis);  // a rotation: left stays left
    EXPECT_EQ(up_axis_from_string(to_string(axis)), axis);
  }
  EXPECT_EQ(up_axis_from_string("Y"), UpAxis::pos_y);
  EXPECT_FALSE(up_axis_from_string("up"));
  EXPECT_EQ(mm_per_unit("Meters"), 1000.0);
  EXPECT_EQ(mm_per_unit("centimetres"), 10.0);
  EXPECT_FALSE(mm_per_unit("inches"));
}

}  // namespace
}  // namespace papilio::io
