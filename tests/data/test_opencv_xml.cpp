// The OpenCV-format XML reader (data/opencv_xml.h) that WILDTRACK's calibrations go through:
// what it reads, and a bad file refused naming its file and line, never a crash.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "intent/data/data_file_error.h"
#include "intent/data/opencv_xml.h"
#include "intent/data/wildtrack.h"

namespace intent::data {
namespace {

// A folder per test process: ctest runs them in parallel.
std::filesystem::path tempFolder() {
  return std::filesystem::temp_directory_path() / ("intent_opencv_xml_" + std::to_string(::getpid()));
}

std::string writeTemp(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(tempFolder());
  const auto path = tempFolder() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// The message readNumbers(key, count) of `text` throws; "" when it reads fine.
std::string refusal(const std::string& text, const char* key, std::size_t count) {
  const std::string path = writeTemp("bad.xml", text);
  std::string message;
  try {
    OpenCvXmlFile(path).numbers(key, count);
  } catch (const DataFileError& e) {
    message = e.what();
  }
  std::filesystem::remove_all(tempFolder());
  return message;
}

const std::string kHead = "<?xml version=\"1.0\"?>\n<opencv_storage>\n";  // lines 1-2

TEST(OpenCvXml, ReadsPlainListsAndMatricesInRowMajorOrder) {
  const std::string path = writeTemp(
      "good.xml",
      kHead +
          "<rvec>\n  1.5 -2 +3e-1\n</rvec>  <!-- a comment -->\n"
          "<m type_id=\"opencv-matrix\"><rows>2</rows><cols>2</cols><dt>d</dt>\n<data>1 2\n 3 4</data></m>\n"
          "<f "
          "type_id=\"opencv-matrix\"><rows>1</rows><cols>1</cols><dt>f</dt><data>0.1</data></f>\n</opencv_storage>\n");
  const OpenCvXmlFile file(path);
  EXPECT_EQ(file.numbers("rvec", 3), (std::vector<double>{1.5, -2.0, 0.3}));
  EXPECT_EQ(file.numbers("m", 4), (std::vector<double>{1, 2, 3, 4}));
  // dt f: the float cv::FileStorage would have stored, widened.
  EXPECT_EQ(file.numbers("f", 1), std::vector<double>{static_cast<double>(0.1f)});
  std::filesystem::remove_all(tempFolder());
}

TEST(OpenCvXml, BadNumbersAreNamedByFileLineAndNode) {
  const std::string bad = refusal(kHead +
                                      "<m "
                                      "type_id=\"opencv-matrix\">\n<rows>1</rows><cols>3</cols><dt>d</"
                                      "dt>\n<data>\n1\n2\nx\n</data></m>\n</opencv_storage>\n",
                                  "m", 3);
  EXPECT_NE(bad.find("bad.xml:8: <m> is not a finite number: 'x'"), std::string::npos) << bad;
  const std::string nan = refusal(kHead + "<tvec>1 nan 2</tvec></opencv_storage>", "tvec", 3);
  EXPECT_NE(nan.find("bad.xml:3: <tvec> is not a finite number: 'nan'"), std::string::npos) << nan;
  const std::string few = refusal(
      kHead +
          "<m type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>d</dt>\n<data>1 2</data></m></opencv_storage>",
      "m", 9);
  EXPECT_NE(few.find("bad.xml:4: <m>: <data> holds 2 numbers, rows x cols is 3 x 3"), std::string::npos) << few;
  const std::string shape = refusal(
      kHead +
          "<m type_id=\"opencv-matrix\"><rows>1</rows><cols>2</cols><dt>d</dt><data>1 2</data></m></opencv_storage>",
      "m", 9);
  EXPECT_NE(shape.find("bad.xml:3: <m>: expected 9 numbers, found 2"), std::string::npos) << shape;
  const std::string rows = refusal(
      kHead +
          "<m type_id=\"opencv-matrix\"><rows>-1</rows><cols>2</cols><dt>d</dt><data>1 2</data></m></opencv_storage>",
      "m", 2);
  EXPECT_NE(rows.find("bad.xml:3: <m><rows> must be 1..1000000"), std::string::npos) << rows;
  const std::string dt = refusal(
      kHead +
          "<m type_id=\"opencv-matrix\"><rows>1</rows><cols>1</cols>\n<dt>u</dt><data>1</data></m></opencv_storage>",
      "m", 1);
  EXPECT_NE(dt.find("bad.xml:4: <m>: <dt> 'u' is not read (only d or f)"), std::string::npos) << dt;
  const std::string big = refusal(
      kHead +
          "<m type_id=\"opencv-matrix\"><rows>1</rows><cols>1</cols><dt>f</dt><data>1e300</data></m></opencv_storage>",
      "m", 1);
  EXPECT_NE(big.find("<m>: a number beyond float's range"), std::string::npos) << big;
}

TEST(OpenCvXml, BadStructureIsNamedByFileAndLine) {
  EXPECT_NE(refusal(kHead + "<rvec>1 2 3</rvec>\n<rvec>1 2 3</rvec></opencv_storage>", "rvec", 3)
                .find("bad.xml:4: <rvec>: given twice (first at line 3)"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "</opencv_storage>", "rvec", 3).find("bad.xml:2: <rvec>: missing"), std::string::npos);
  EXPECT_NE(refusal(kHead + "<rvec>1 <x/> 2</rvec></opencv_storage>", "rvec", 2)
                .find("bad.xml:3: <rvec>: <x> inside a list of numbers"),
            std::string::npos);
  EXPECT_NE(refusal(kHead + "<rvec type_id=\"opencv-seq\">1</rvec></opencv_storage>", "rvec", 1)
                .find("type_id 'opencv-seq' is not read"),
            std::string::npos);
  EXPECT_NE(refusal("<?xml version=\"1.0\"?>\n<storage/>", "rvec", 3).find("bad.xml:2: the root element is <storage>"),
            std::string::npos);
  const std::string unclosed = refusal(kHead + "<rvec>1 2 3</tvec>\n</opencv_storage>", "rvec", 3);
  EXPECT_NE(unclosed.find("bad.xml:3: not well-formed XML (XML_ERROR_MISMATCHED_ELEMENT: XMLElement name=rvec)"),
            std::string::npos)
      << unclosed;
  EXPECT_NE(refusal(kHead + std::string("\n<rvec>1\0 2</rvec>", 16), "rvec", 3).find("bad.xml:4: a NUL byte"),
            std::string::npos);
  EXPECT_NE(refusal("", "rvec", 3).find("bad.xml: not well-formed XML (XML_ERROR_EMPTY_DOCUMENT)"), std::string::npos);
  EXPECT_NE(refusal("<?xml version=\"1.0\"?>\n<!-- no element -->", "rvec", 3).find("bad.xml: "), std::string::npos);
  EXPECT_NE(refusal(std::string(OpenCvXmlFile::kMaxBytes + 1, ' '), "rvec", 3).find("larger than 1 MiB"),
            std::string::npos);
}

// fuzz_wildtrack_calibration's input that made OpenCV 4.6's cv::FileStorage dereference NULL:
// split at its first NUL into the extrinsic and the intrinsic file, as the fuzz target does.
TEST(OpenCvXml, FuzzFindingOpenCvFileStorageSegvIsARefusal) {
  std::ifstream in(std::string(INTENT_FUZZ_FINDINGS_DIR) + "/wildtrack_calibration-opencv-filestorage-segv",
                   std::ios::binary);
  ASSERT_TRUE(in) << INTENT_FUZZ_FINDINGS_DIR;
  const std::string input((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t split = input.find('\0');
  ASSERT_NE(split, std::string::npos);
  const std::string extrinsic = writeTemp("extr.xml", input.substr(0, split));
  const std::string intrinsic = writeTemp("intr.xml", input.substr(split + 1));
  try {
    readWildtrackCalibration(extrinsic, intrinsic);
    FAIL() << "accepted the broken calibration pair";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.path(), intrinsic) << e.what();  // the intrinsic file is read first
    EXPECT_GT(e.line(), 0u) << e.what();
    std::printf("refused: %s\n", e.what());
  }
  // Its NULs out: the rest, broken XML, reaches the parser and is refused there.
  std::string text = input.substr(split + 1);
  std::erase(text, '\0');
  const std::string parsed = writeTemp("intr.xml", text);
  try {
    readWildtrackCalibration(extrinsic, parsed);
    FAIL() << "accepted the broken intrinsic file";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.path(), parsed) << e.what();
    std::printf("refused: %s\n", e.what());
  }
  std::filesystem::remove_all(tempFolder());
}

}  // namespace
}  // namespace intent::data
