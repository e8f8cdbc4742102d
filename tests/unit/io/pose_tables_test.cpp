// DLTdv, Anipose and DeepLabCut 3D point tables: hand-written files with known counts and values.
#include <papilio/io/pose_tables.hpp>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>
#include <papilio/io/format_registry.hpp>

#include "support/paths.hpp"

namespace papilio::io {
namespace {

Expected<Capture> read_as(const char* format, const std::string& text, std::optional<double> rate_hz = 250.0) {
  ParseContext context;
  context.source = "points.csv";
  context.rate_hz = rate_hz;
  return parse_capture(*find_format(format), text, context);
}

bool has_warning(const Capture& c, const std::string& part) {
  for (const std::string& w : c.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

// DLTdv writes a comma after the last header cell.
const std::string k_xyzpts = "pt1_X,pt1_Y,pt1_Z,pt2_X,pt2_Y,pt2_Z,\n"
                             "1.5,2.5,3.5,NaN,NaN,NaN\n"
                             "1.6,2.6,3.6,10,20,30\n"
                             "NaN,NaN,NaN,11,21,31\n";
const std::string k_xyzres = "pt1_dltres,pt2_dltres,\n0.8,NaN\n0.9,1.2\nNaN,1.1\n";

TEST(DltdvCsv, PointsWithTheirResidualFile) {
  ParseContext context;
  context.source = "trialxyzpts.csv";
  context.rate_hz = 1000.0;
  const auto c = parse_dltdv(k_xyzpts, k_xyzres, context);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->n_frames(), 3u);
  EXPECT_EQ(c->marker(1).name, "pt2");
  EXPECT_EQ(c->rate_hz(), 1000.0);
  EXPECT_DOUBLE_EQ(c->position(1, 1).z(), 30.0);
  EXPECT_TRUE(c->is_missing(0, 1));
  EXPECT_TRUE(c->is_missing(2, 0));
  ASSERT_TRUE(c->has_quality());
  EXPECT_FLOAT_EQ(c->residual(1, 1), 1.2f);
  EXPECT_EQ(c->metadata.at("residual_units"), "px");
}

TEST(DltdvCsv, WithoutResidualFileRateRequiredUnitsWarned) {
  const auto c = read_as("dltdv", k_xyzpts);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_FALSE(c->has_quality());
  EXPECT_TRUE(has_warning(*c, "dltdv files do not state their length unit; read as mm"));
  const auto no_rate = read_as("dltdv", k_xyzpts, std::nullopt);
  ASSERT_FALSE(no_rate);
  EXPECT_EQ(no_rate.error().code, ErrorCode::usage);
  EXPECT_NE(no_rate.error().message.find("give --rate"), std::string::npos);
}

TEST(DltdvCsv, ResidualFileBesideTheCaptureIsFoundAndMetresConverted) {
  test::TempDir dir;
  test::write_text(dir / "trial01xyzpts.csv", k_xyzpts);
  test::write_text(dir / "trial01xyzres.csv", k_xyzres);
  ReadOptions options;
  options.rate_hz = 500.0;
  options.units = "m";
  const auto c = read_capture(dir / "trial01xyzpts.csv", options);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->metadata.at("format"), "dltdv");
  EXPECT_DOUBLE_EQ(c->position(1, 1).x(), 10000.0);
  EXPECT_FLOAT_EQ(c->residual(2, 1), 1.1f);  // pixels: not scaled with the positions
  EXPECT_EQ(c->metadata.at("dltdv_residual_file"), (dir / "trial01xyzres.csv").string());
}

TEST(DltdvCsv, MismatchedResidualFileIsIgnoredWithAWarning) {
  ParseContext context;
  context.source = "a.csv";
  context.rate_hz = 100.0;
  const auto c = parse_dltdv(k_xyzpts, std::string("pt1_dltres\n0.1\n"), context);
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->has_quality());
  EXPECT_TRUE(has_warning(*c, "residuals not read"));
}

TEST(DltdvCsv, MalformedHeadersAndCells) {
  const auto two = read_as("dltdv", "pt1_X,pt1_Y\n1,2\n");
  ASSERT_FALSE(two);
  EXPECT_NE(two.error().message.find("points.csv: line 1: expected <point>_X,<point>_Y,<point>_Z"), std::string::npos);
  const auto cell = read_as("dltdv", "a_X,a_Y,a_Z\n1,2,x\n");
  ASSERT_FALSE(cell);
  EXPECT_EQ(cell.error().message, "points.csv: line 2: column 3: not a number: 'x'");
  const auto ragged = read_as("dltdv", "a_X,a_Y,a_Z\n1,2,3\n1,2\n");
  ASSERT_TRUE(ragged);  // a short row: its missing cells are missing, warned
  EXPECT_TRUE(ragged->is_missing(1, 0));
  EXPECT_TRUE(has_warning(*ragged, "1 row ends before the last column"));
}

const std::string k_anipose =
    "thorax_x,thorax_y,thorax_z,thorax_error,thorax_ncams,thorax_score,wing_r_x,wing_r_y,wing_r_z,wing_r_error,"
    "wing_r_ncams,wing_r_score,M_00,M_01,M_02,M_10,M_11,M_12,M_20,M_21,M_22,center_0,center_1,center_2,fnum\n"
    "1.0,2.0,3.0,0.5,3,0.9,4.0,5.0,6.0,1.5,2,0.8,1,0,0,0,1,0,0,0,1,10,20,30,0\n"
    "1.1,2.1,3.1,0.6,3,0.9,,,,,,,1,0,0,0,1,0,0,0,1,10,20,30,1\n"
    "1.3,2.3,3.3,0.7,3,0.9,4.3,5.3,6.3,1.2,2,0.7,1,0,0,0,1,0,0,0,1,10,20,30,3\n";

TEST(AniposeCsv, BodyPartsErrorsAxesAndFrameNumbers) {
  const auto c = read_as("anipose", k_anipose);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->marker(1).name, "wing_r");
  EXPECT_EQ(c->n_frames(), 4u);  // fnum 0, 1, 3: frame 2 missing
  EXPECT_TRUE(c->is_missing(2, 0));
  EXPECT_TRUE(c->is_missing(1, 1));  // blank cells
  EXPECT_DOUBLE_EQ(c->position(3, 1).y(), 5.3);
  EXPECT_FLOAT_EQ(c->residual(3, 1), 1.2f);
  EXPECT_EQ(c->metadata.at("anipose_M"), "1 0 0 0 1 0 0 0 1");
  EXPECT_EQ(c->metadata.at("anipose_center"), "10 20 30");
  EXPECT_TRUE(has_warning(*c, "1 missing frame inserted"));
}

TEST(AniposeCsv, WithoutAxisColumns) {
  const std::string plain = "a_x,a_y,a_z,a_error,a_score\n1,2,3,0.1,1\n4,5,6,0.2,1\n";
  EXPECT_EQ((*choose_reader("p.csv", "csv", plain, std::nullopt))->name, "anipose");
  const auto c = read_as("anipose", plain);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 2u);
  EXPECT_EQ(c->metadata.count("anipose_M"), 0u);
  EXPECT_DOUBLE_EQ(c->position(1, 0).z(), 6.0);
}

const std::string k_dlc_single = "scorer,DLC_3D,DLC_3D,DLC_3D,DLC_3D,DLC_3D,DLC_3D\n"
                                 "bodyparts,thorax,thorax,thorax,wingL,wingL,wingL\n"
                                 "coords,x,y,z,x,y,z\n"
                                 "0,1,2,3,4,5,6\n"
                                 "1,1.1,2.1,3.1,,,\n";

TEST(Dlc3dCsv, SingleAnimalInTheFirstCamerasFrame) {
  const auto c = read_as("dlc3d", k_dlc_single);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->marker(0).name, "thorax");
  EXPECT_EQ(c->n_frames(), 2u);
  EXPECT_TRUE(c->is_missing(1, 1));
  // OpenCV camera frame, +Y down: (x, y, z) -> (x, z, -y).
  EXPECT_DOUBLE_EQ(c->position(0, 1).y(), 6.0);
  EXPECT_DOUBLE_EQ(c->position(0, 1).z(), -5.0);
  EXPECT_EQ(c->metadata.at("up_axis"), "-y");
  EXPECT_EQ(c->metadata.at("dlc_scorer"), "DLC_3D");
}

TEST(Dlc3dCsv, MultiAnimalNamesIndividualAndBodyPart) {
  const std::string text = "scorer,s,s,s,s,s,s\nindividuals,bf1,bf1,bf1,bf2,bf2,bf2\n"
                           "bodyparts,thorax,thorax,thorax,thorax,thorax,thorax\ncoords,x,y,z,x,y,z\n0,1,2,3,4,5,6\n";
  const auto c = read_as("dlc3d", text);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->marker(0).name, "bf1:thorax");
  EXPECT_EQ(c->marker(1).name, "bf2:thorax");
  EXPECT_EQ(c->metadata.at("dlc_multi_animal"), "true");
}

TEST(Dlc3dCsv, TwoDimensionalAndTruncatedFilesAreOneLineErrors) {
  const auto flat = read_as("dlc3d", "scorer,s,s,s\nbodyparts,a,a,a\ncoords,x,y,likelihood\n0,1,2,0.9\n");
  ASSERT_FALSE(flat);
  EXPECT_NE(flat.error().message.find("a 2D DeepLabCut file"), std::string::npos);
  const auto cut = read_as("dlc3d", "scorer,s,s,s\nbodyparts,a,a,a\n");
  ASSERT_FALSE(cut);
  EXPECT_NE(cut.error().message.find("points.csv: line 3: the file ends before the 'coords"), std::string::npos);
}

}  // namespace
}  // namespace papilio::io
