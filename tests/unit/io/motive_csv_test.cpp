// OptiTrack Motive CSV: hand-written takes (markers only, rigid bodies with their markers, a
// skeleton without the header line, jumps in the Frame column) with known counts, units and values.
#include <papilio/io/motive_csv.hpp>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <papilio/io/format_registry.hpp>
#include <papilio/io/roles.hpp>

namespace papilio::io {
namespace {

Expected<Capture> read_motive(const std::string& text, ParseContext context = {}) {
  if (context.source.empty()) context.source = "take.csv";
  return parse_capture(*find_format("motive"), text, context);
}

bool has_warning(const Capture& c, const std::string& part) {
  for (const std::string& w : c.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

const std::string k_key_line =
    "Format Version,1.23,Take Name,flight 01,Take Notes,,Capture Frame Rate,240.000000,Export Frame Rate,120.000000,"
    "Capture Start Time,2024-05-01 10.11.12.134 AM,Capture Start Frame,1200,Total Frames in Take,3,Total Exported "
    "Frames,3,Rotation Type,Quaternion,Length Units,Meters,Coordinate Space,Global\n,\n";

// Two labelled markers and an unlabelled one; metres, +Y up.
const std::string k_marker_take = k_key_line +
    ",Type,Marker,Marker,Marker,Marker,Marker,Marker,Marker,Marker,Marker\n"
    ",Name,Butterfly:T,Butterfly:T,Butterfly:T,Butterfly:RW,Butterfly:RW,Butterfly:RW,Unlabeled 1000,Unlabeled 1000,"
    "Unlabeled 1000\n"
    ",ID,1,1,1,2,2,2,1000,1000,1000\n"
    ",,Position,Position,Position,Position,Position,Position,Position,Position,Position\n"
    "Frame,Time (Seconds),X,Y,Z,X,Y,Z,X,Y,Z\n"
    "0,0.000000,0.100000,0.200000,0.300000,0.110000,0.210000,0.250000,,,\n"
    "1,0.008333,0.101000,0.201000,0.301000,,,,1.000000,2.000000,3.000000\n"
    "2,0.016667,0.102000,0.202000,0.302000,0.112000,0.212000,0.252000,,,\n";

TEST(MotiveCsv, MarkerTakeKeepsNamesAndConvertsMetresAndYUp) {
  const auto c = read_motive(k_marker_take);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 3u);
  ASSERT_EQ(c->n_markers(), 3u);
  EXPECT_EQ(c->marker(0).name, "Butterfly:T");
  EXPECT_EQ(c->marker(2).name, "Unlabeled 1000");  // kept as is: a fragment for the clean stage
  EXPECT_EQ(c->rate_hz(), 120.0);                  // Export Frame Rate, not Capture Frame Rate
  // (0.1, 0.2, 0.3) m, +Y up -> (100, -300, 200) mm, +Z up.
  EXPECT_NEAR(c->position(0, 0).x(), 100.0, 1e-9);
  EXPECT_NEAR(c->position(0, 0).y(), -300.0, 1e-9);
  EXPECT_NEAR(c->position(0, 0).z(), 200.0, 1e-9);
  EXPECT_TRUE(c->is_missing(1, 1));
  EXPECT_EQ(c->missing_count(2), 2u);
  EXPECT_EQ(c->fill(0, 0), FillMethod::measured);
  EXPECT_EQ(c->metadata.at("units"), "m");
  EXPECT_EQ(c->metadata.at("up_axis"), "+y");
  EXPECT_EQ(c->metadata.at("motive_take_name"), "flight 01");
  EXPECT_EQ(c->metadata.at("motive_capture_start_frame"), "1200");
  EXPECT_EQ(c->metadata.at("motive_first_frame"), "0");
  EXPECT_TRUE(c->warnings.empty()) << c->warnings.front();
}

// A rigid body with its three solved markers, and the same three as measured markers.
std::string rigid_body_take(const std::string& units) {
  std::string s = "Format Version,1.23,Export Frame Rate,100,Total Exported Frames,2,Length Units," + units + "\n\n";
  s += ",Type,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body";
  for (int k = 1; k <= 3; ++k) s += ",Rigid Body Marker,Rigid Body Marker,Rigid Body Marker,Rigid Body Marker";
  for (int k = 1; k <= 3; ++k) s += ",Marker,Marker,Marker";
  s += "\n,Name,thorax,thorax,thorax,thorax,thorax,thorax,thorax,thorax";
  for (int k = 1; k <= 3; ++k) s += fmt::format(",thorax:M{0},thorax:M{0},thorax:M{0},thorax:M{0}", k);
  for (int k = 1; k <= 3; ++k) s += fmt::format(",thorax:M{0},thorax:M{0},thorax:M{0}", k);
  s += "\n,ID,1,1,1,1,1,1,1,1,11,11,11,11,12,12,12,12,13,13,13,13,4,4,4,5,5,5,6,6,6\n";
  s += ",,Rotation,Rotation,Rotation,Rotation,Position,Position,Position,Mean Marker Error";
  for (int k = 1; k <= 3; ++k) s += ",Position,Position,Position,Marker Quality";
  for (int k = 1; k <= 3; ++k) s += ",Position,Position,Position";
  s += "\nFrame,Time (Seconds),X,Y,Z,W,X,Y,Z,";
  for (int k = 1; k <= 3; ++k) s += ",X,Y,Z,";
  for (int k = 1; k <= 3; ++k) s += ",X,Y,Z";
  s += "\n0,0.00,0,0,0,1,10,20,30,0.5,11,20,30,1,12,20,30,1,13,20,30,1,11.1,20,30,12.1,20,30,13.1,20,30\n";
  s += "1,0.01,0,0,0,1,10,21,30,0.25,11,21,30,1,12,21,30,1,13,21,30,1,,,,12.1,21,30,13.1,21,30\n";
  return s;
}

TEST(MotiveCsv, RigidBodyPositionAndSolvedMarkersAreMarkedSolvedAndNeverGuessed) {
  auto c = read_motive(rigid_body_take("Millimeters"));
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 7u);  // the rigid body, its 3 solved markers, 3 measured markers
  EXPECT_EQ(c->marker(0).name, "thorax");
  EXPECT_EQ(c->marker(1).name, "thorax:M1 (rigid body marker)");
  EXPECT_EQ(c->marker(4).name, "thorax:M1");
  for (std::size_t m = 0; m < 4; ++m) EXPECT_EQ(c->fill(0, m), FillMethod::solved) << m;
  EXPECT_EQ(c->fill(0, 4), FillMethod::measured);
  EXPECT_TRUE(c->is_missing(1, 4));
  ASSERT_TRUE(c->has_quality());
  EXPECT_FLOAT_EQ(c->residual(0, 0), 0.5f);   // Mean Marker Error, mm
  EXPECT_FLOAT_EQ(c->residual(1, 0), 0.25f);
  EXPECT_EQ(c->metadata.at("motive_rotation_columns_ignored"), "4");
  EXPECT_EQ(c->metadata.at("motive_marker_quality_columns_ignored"), "3");
  ASSERT_TRUE(assign_roles(*c, MarkerMap{}, true));
  EXPECT_EQ(c->marker(0).role, Role::other);  // a rigid body called thorax is not the thorax by guessing
  EXPECT_NE(describe_roles(*c).find("'thorax' (none, solved: never guessed)"), std::string::npos);
}

TEST(MotiveCsv, LengthUnitsConvertToMillimetres) {
  const auto mm = read_motive(rigid_body_take("Millimeters"));
  const auto cm = read_motive(rigid_body_take("Centimeters"));
  const auto m = read_motive(rigid_body_take("Meters"));
  ASSERT_TRUE(mm && cm && m);
  // (10, 20, 30) file units, +Y up -> (10, -30, 20) * mm per unit.
  EXPECT_DOUBLE_EQ(mm->position(0, 0).y(), -30.0);
  EXPECT_DOUBLE_EQ(cm->position(0, 0).y(), -300.0);
  EXPECT_DOUBLE_EQ(m->position(0, 0).y(), -30000.0);
  EXPECT_FLOAT_EQ(m->residual(0, 0), 500.0f);  // the residual is a length too
  EXPECT_EQ(cm->metadata.at("units"), "cm");
}

// A skeleton export without the key line, with a Parent row; the rate comes from the times.
const std::string k_skeleton =
    ",Type,Bone,Bone,Bone,Bone,Bone,Bone,Bone,Bone Marker,Bone Marker,Bone Marker\r\n"
    ",Name,Fly_Thorax,Fly_Thorax,Fly_Thorax,Fly_Thorax,Fly_Thorax,Fly_Thorax,Fly_Thorax,Fly_W,Fly_W,Fly_W\r\n"
    ",ID,1,1,1,1,1,1,1,2,2,2\r\n"
    ",Parent,,,,,,,,Fly_Thorax,Fly_Thorax,Fly_Thorax\r\n"
    ",,Rotation,Rotation,Rotation,Rotation,Position,Position,Position,Position,Position,Position\r\n"
    "Frame,Time (Seconds),X,Y,Z,W,X,Y,Z,X,Y,Z\r\n"
    "10,1.000,0,0,0,1,0.1,0.2,0.3,0.4,0.5,0.6\r\n"
    "11,1.005,0,0,0,1,0.1,0.2,0.3,0.4,0.5,0.6\r\n"
    "12,1.010,0,0,0,1,0.1,0.2,0.3,0.4,0.5,0.6\r\n";

TEST(MotiveCsv, WithoutHeaderLineWithParentRow) {
  const auto c = read_motive(k_skeleton);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->n_frames(), 3u);
  EXPECT_NEAR(c->rate_hz(), 200.0, 1e-9);          // 2 frames in 0.010 s
  EXPECT_EQ(c->metadata.at("motive_first_frame"), "10");
  EXPECT_EQ(c->metadata.at("motive_first_time_s"), "1");
  EXPECT_EQ(c->fill(0, 1), FillMethod::solved);     // a bone marker
  EXPECT_DOUBLE_EQ(c->position(0, 1).z(), 500.0);   // metres assumed (Motive's default), warned
  EXPECT_TRUE(has_warning(*c, "no Length Units"));
}

TEST(MotiveCsv, WithoutAnyHeaderRowsEveryTripleIsAMarker) {
  ParseContext context;
  context.rate_hz = 100.0;
  const auto c = read_motive("0,0.00,0.1,0.2,0.3,1,2,3\n1,0.01,0.1,0.2,0.4,,,\n", context);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->marker(1).name, "Marker 2");
  EXPECT_TRUE(c->is_missing(1, 1));
  EXPECT_DOUBLE_EQ(c->position(1, 0).y(), -400.0);  // metres assumed, +Y up
  EXPECT_TRUE(has_warning(*c, "no header rows"));
  const auto ragged = read_motive("0,0.00,0.1,0.2,0.3,1\n", context);
  ASSERT_FALSE(ragged);
  EXPECT_NE(ragged.error().message.find("4 columns after Frame and Time, not X, Y, Z triples"), std::string::npos);
}

TEST(MotiveCsv, FrameJumpsKeepRowsInTimeWithAWarning) {
  std::string text = k_marker_take;
  text.replace(text.find("\n2,0.016667"), 11, "\n5,0.041667");
  const auto c = read_motive(text);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 6u);  // frames 0, 1 and 5, with 2..4 missing between
  for (std::size_t f = 2; f < 5; ++f) EXPECT_TRUE(c->is_missing(f, 0)) << f;
  EXPECT_NEAR(c->position(5, 0).x(), 102.0, 1e-9);
  EXPECT_TRUE(has_warning(*c, "3 missing frames inserted"));
  EXPECT_FALSE(has_warning(*c, "Total Exported Frames"));  // it counts the 3 rows
}

TEST(MotiveCsv, TotalExportedFramesDisagreeingIsAWarning) {
  std::string text = k_marker_take;
  text.replace(text.find("Total Exported Frames,3"), 23, "Total Exported Frames,9");
  const auto c = read_motive(text);
  ASSERT_TRUE(c);
  EXPECT_TRUE(has_warning(*c, "Total Exported Frames says 9 but the file has 3 rows"));
}

TEST(MotiveCsv, QuotedCellsCrlfAndALastEmptyCell) {
  std::string text = "\"Format Version\",\"1.23\",\"Take Name\",\"take, \"\"a\"\"\",Export Frame Rate,50,"
                     "Length Units,Millimeters,\r\n,\r\n"
                     ",Type,Marker,Marker,Marker,\r\n,Name,\"T, 1\",\"T, 1\",\"T, 1\",\r\n"
                     ",,Position,Position,Position,\r\nFrame,Time (Seconds),X,Y,Z,\r\n0,0,1,2,3,\r\n1,0.02,1,2,4,\r\n";
  const auto c = read_motive(text);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->marker(0).name, "T, 1");
  EXPECT_EQ(c->metadata.at("motive_take_name"), "take, \"a\"");
  EXPECT_EQ(c->n_frames(), 2u);
  EXPECT_DOUBLE_EQ(c->position(1, 0).z(), 2.0);
  EXPECT_DOUBLE_EQ(c->position(1, 0).y(), -4.0);
}

TEST(MotiveCsv, UpAxisAndUnitsOptionsOverrideTheDefaults) {
  ParseContext context;
  context.up_axis = UpAxis::pos_z;
  context.units = "mm";
  const auto c = read_motive(k_marker_take, context);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->position(0, 0).y(), 0.2);  // no turn, no metres
  EXPECT_EQ(c->metadata.at("up_axis"), "+z");
  EXPECT_EQ(c->metadata.at("units"), "mm");
  EXPECT_TRUE(has_warning(*c, "--units mm overrides the file's unit m"));
}

TEST(MotiveCsv, MalformedTakesAreOneLineErrors) {
  const auto expect_error = [](const std::string& text, const std::string& part) {
    const auto c = read_motive(text);
    ASSERT_FALSE(c) << part;
    EXPECT_NE(c.error().message.find(part), std::string::npos) << c.error().message;
    EXPECT_EQ(c.error().message.find('\n'), std::string::npos);
    EXPECT_EQ(c.error().message.rfind("take.csv: ", 0), 0u);
  };
  const std::string head = k_marker_take.substr(0, k_marker_take.find("Frame,Time"));
  expect_error(head, "the file ends in its header, before the 'Frame,Time (Seconds),X,Y,Z,...' row");
  std::string two = k_marker_take;  // Unlabeled 1000 with X and Y only
  two.replace(two.find(",Position\nFrame"), 9, ",Rotation");
  expect_error(two, "column 9: Marker 'Unlabeled 1000' has Position X, Y instead of X, Y, Z");
  std::string unit = k_marker_take;
  unit.replace(unit.find("Meters"), 6, "Inches");
  expect_error(unit, "Length Units 'Inches' is not a known unit");
  expect_error(k_marker_take + "1,0.03,1,2,3,4,5,6,7,8,9\n", "line 11: frame number 1 does not follow frame 2");
  expect_error(k_marker_take + "3,0.03,1,2,x,4,5,6,7,8,9\n", "line 11: column 5: not a number: 'x'");
  std::string no_measure = k_marker_take;
  no_measure.erase(no_measure.find(",,Position"), no_measure.find("Frame,Time") - no_measure.find(",,Position"));
  expect_error(no_measure, "no ',,Rotation,...,Position,...' row");
}

TEST(MotiveCsv, RaggedRowsAreAWarnedPartialRead) {
  const auto c = read_motive(k_marker_take + "3,0.025,0.1,0.2\n");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 4u);
  EXPECT_TRUE(c->is_missing(3, 0));  // only x and y: the sample is missing
  EXPECT_TRUE(has_warning(*c, "1 row ends before the last column"));
  EXPECT_TRUE(has_warning(*c, "samples had only some of x, y, z"));
}

TEST(MotiveCsv, SniffedByItsFirstLine) {
  EXPECT_TRUE(looks_like_motive_csv(k_marker_take));
  EXPECT_TRUE(looks_like_motive_csv(k_skeleton));
  EXPECT_FALSE(looks_like_motive_csv("frame,time,a_x\n"));
  EXPECT_EQ((*choose_reader("t.csv", "csv", k_marker_take, std::nullopt))->name, "motive");
}

}  // namespace
}  // namespace papilio::io
