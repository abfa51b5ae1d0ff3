// Readers against headers that lie and values that do not parse (issue 17): every size computation is
// checked for overflow, nothing is allocated from a header before the body proves it, and ASCII PCD
// values follow the text reader's grammar and messages (a decimal comma, 'abc', '0x1p3' and '1e-50' were
// read as 44.433, 0, 8 and 0).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "spacecurve/common/error.h"
#include "spacecurve/io/point_reader.h"
#include "support/scratch_dir.h"

namespace spacecurve::io {
namespace {
namespace fs = std::filesystem;

class ReaderLimits : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = spacecurve::test::scratchDir("limits"); }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes `content` to `name` and returns the InputError message of reading it ("" if it reads).
  std::string errorOf(const std::string& name, const std::string& content) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    try {
      readPoints(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return {};
  }
  fs::path dir_;
};

std::string header(const std::string& fields, const std::string& sizes, const std::string& types,
                   const std::string& counts, const std::string& width, const std::string& data) {
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts +
         "\nWIDTH " + width + "\nHEIGHT 1\nPOINTS " + width + "\nDATA " + data + "\n";
}

std::string repeat(const std::string& item, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? " " : "") + item;
  return out;
}

// The crafted 148 KB file of the issue: WIDTH 2^28 times a 2^36-byte row is 2^64 bytes, which wrapped the
// size check to 0 and segfaulted in plan, fit-cylinder and render.
TEST_F(ReaderLimits, ARowSizeThatWrapsTheProductIsAnErrorNotACrash) {
  const int fields = 8192;  // x y z plus 8189 fields of 2^20 doubles: about 2^36 bytes a row
  const std::string names = "x y z " + repeat("f", fields - 3);
  const std::string h = header(names, "4 4 4 " + repeat("8", fields - 3), repeat("F", fields),
                               "1 1 1 " + repeat("1048576", fields - 3), "268435456", "binary");
  const std::string message = errorOf("crafted.pcd", h + std::string(100, '\0'));
  EXPECT_NE(message.find("crafted.pcd:5: more than 2^24 values per point"), std::string::npos) << message;
  // Within the value limit, the product of points and row bytes may still pass 2^32 (PCL's own limit) or
  // the body: a division decides, never a product that could wrap.
  const std::string wide = header("x y z w", "4 4 4 8", "F F F F", "1 1 1 1048576", "68719476736", "binary");
  const std::string m2 = errorOf("wide.pcd", wide + std::string(64, '\0'));
  EXPECT_NE(m2.find("truncated binary PCD: header says 68719476736 points"), std::string::npos) << m2;
}

// A 100-byte PCD claiming 2^36 points got "internal error: std::bad_alloc": the points were allocated
// before the body was checked. Binary, ascii and compressed bodies must prove the count first.
TEST_F(ReaderLimits, AHeaderClaimingBillionsOfPointsAllocatesNothing) {
  const auto h = [](const char* data) {
    return header("x y z", "4 4 4", "F F F", "1 1 1", "68719476736", data);
  };
  const std::string binary = errorOf("b.pcd", h("binary") + std::string(24, '\1'));
  EXPECT_NE(binary.find("truncated binary PCD: header says 68719476736 points"), std::string::npos) << binary;
  const std::string ascii = errorOf("a.pcd", h("ascii") + "1 2 3\n4 5 6\n");
  EXPECT_NE(ascii.find("truncated: header says 68719476736 points, file has 2 data lines"), std::string::npos)
      << ascii;
  const std::string huge = header("x y z", "4 4 4", "F F F", "1 1 1", "300000000", "binary_compressed");
  const std::string compressed =
      errorOf("c.pcd", huge + std::string("\x10\0\0\0\0\x0e\x27\x07", 8) + std::string(16, 'x'));
  EXPECT_FALSE(compressed.empty());
  EXPECT_EQ(compressed.find("bad_alloc"), std::string::npos) << compressed;
  // PLY: vertices allocated by PCL from the header, now proved by the body first (binary with a list
  // element before them, ascii by the bytes its lines need).
  const std::string ply_list =
      errorOf("l.ply",
              "ply\nformat binary_little_endian 1.0\nelement face 1000000000\nproperty list uchar int "
              "vertex_indices\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              "end_header\n" +
                  std::string(64, '\0'));
  EXPECT_NE(ply_list.find("truncated binary PLY: its vertices need at least 1000000036 bytes"),
            std::string::npos)
      << ply_list;
  const std::string ply_ascii =
      errorOf("a.ply",
              "ply\nformat ascii 1.0\nelement vertex 68719476736\nproperty float x\nproperty float y\n"
              "property float z\nend_header\n1 2 3\n");
  EXPECT_NE(ply_ascii.find("truncated PLY: fewer vertex lines than the header says"), std::string::npos)
      << ply_ascii;
  // A list among the vertex's properties whose count changes from one vertex to the next: PCL's PLYReader
  // sizes the points by the first and asserts on the second (SIGABRT); refused, binary and ascii.
  const std::string header =
      "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "property list uchar int vertex_indices\nend_header\n";
  const std::string binary_list =
      errorOf("v.ply", "ply\nformat binary_little_endian 1.0\n" + header + std::string(12, '\0') +
                           std::string("\x01\x07\0\0\0", 5) + std::string(12, '\0') +
                           std::string("\x02\x07\0\0\0\x08\0\0\0", 9));
  EXPECT_NE(
      binary_list.find("v.ply: vertex 1's list property 'vertex_indices' has 2 items, the first vertex's 1"),
      std::string::npos)
      << binary_list;
  const std::string ascii_list =
      errorOf("a.ply", "ply\nformat ascii 1.0\n" + header + "0 0 0 1 7\n1 1 1 3 7 8 9\n");
  EXPECT_NE(ascii_list.find("a.ply:10: vertex 1's list property 'vertex_indices' has 3 items"),
            std::string::npos)
      << ascii_list;
  // A short first ascii line and a count type PCL's parser refuses are left to it (no read out of bounds
  // here); a binary file that ends inside a vertex's list is truncated.
  const auto listMessage = [&](const std::string& name, const std::string& content) {
    return errorOf(name, content).find("list property") != std::string::npos;
  };
  EXPECT_FALSE(listMessage("s.ply", "ply\nformat ascii 1.0\n" + header + "0 0 0\n1 1 1 3 7 8 9\n"));
  const std::string float_count =
      "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "property list float int vertex_indices\nend_header\n";
  EXPECT_FALSE(
      listMessage("f.ply", "ply\nformat binary_little_endian 1.0\n" + float_count + std::string(40, '\x7f')));
  const std::string cut = errorOf("t.ply", "ply\nformat binary_little_endian 1.0\n" + header +
                                               std::string(12, '\0') + std::string("\x01\x07\0\0\0", 5) +
                                               std::string(12, '\0') + std::string("\x01\x07", 2));
  EXPECT_NE(cut.find("t.ply: truncated binary PLY: the file ends inside vertex 1"), std::string::npos) << cut;
  // One vertex whose list holds 4 items: PCL allots 12 + 4 bytes, the vertex needs 12 + 16 (fuzz_ply_reader).
  const std::string one =
      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "property list uchar int vertex_indices\nend_header\n";
  const std::string big =
      errorOf("o.ply", "ply\nformat binary_little_endian 1.0\n" + one + std::string(12, '\0') +
                           std::string("\x04", 1) + std::string(16, '\0'));
  EXPECT_NE(big.find("o.ply: the first vertex's lists hold 28 bytes, more than PCL's reader allots for all 1 "
                     "vertices (16)"),
            std::string::npos)
      << big;
  EXPECT_NE(errorOf("p.ply", "ply\nformat ascii 1.0\n" + one + "0 0 0 4 1 2 3 4\n").find("hold 28 bytes"),
            std::string::npos);
}

std::string asciiPcd(const std::string& types, const std::string& sizes, const std::string& fourth_row) {
  std::string rows;
  for (int i = 0; i < 8; ++i) {
    const double a = i * 0.7;
    rows += (i == 3 ? fourth_row
                    : std::to_string(45 * std::cos(a)) + " " + std::to_string(45 * std::sin(a)) + " " +
                          std::to_string(i) + " 7") +
            "\n";
  }
  return header("x y z label", sizes, types, "1 1 1 1", "8", "ascii") + rows;
}

TEST_F(ReaderLimits, AsciiPcdValuesFollowTheTextReadersGrammarAndMessages) {
  struct Case {
    std::string row, message;
  };
  const Case cases[] = {
      {"45,000 0 1 7", "v.pcd:13: column 1: '45,000' has a decimal comma; expected a decimal point (45.000)"},
      {"abc 0 1 7", "v.pcd:13: column 1: 'abc' is not a number; expected a decimal x"},
      {"0x1p3 0 1 7", "v.pcd:13: column 1: '0x1p3' is not a number; expected a decimal x"},
      {"1 +-52e0 1 7",
       "v.pcd:13: column 3: '+-52e0' is not a number; expected a decimal y"},  // fuzz_ascii_pcd
      {"1 2 ++3 7", "v.pcd:13: column 5: '++3' is not a number; expected a decimal z"},
      {"1 1e-50 1 7",
       "v.pcd:13: column 3: '1e-50' is too small for a float (TYPE F SIZE 4) (it would read as 0)"},
      {"1 2 1e39 7", "v.pcd:13: column 5: '1e39' is beyond the range of a float (TYPE F SIZE 4)"},
      {"1 2 3 7.5",
       "v.pcd:13: column 7: '7.5' is not an integer; expected an integer value of field 'label'"},
      {"1 2 3 256", "v.pcd:13: column 7: '256' is beyond the range of an unsigned integer (TYPE U SIZE 1)"},
      {"1 2 3 -1", "v.pcd:13: column 7: '-1' is beyond the range of an unsigned integer (TYPE U SIZE 1)"},
      {"1 2 3 " + std::string(100000, '9'), "(100000 bytes) is beyond the range"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.row.substr(0, 40));
    const std::string message = errorOf("v.pcd", asciiPcd("F F F U", "4 4 4 1", c.row));
    EXPECT_NE(message.find(c.message), std::string::npos) << message;
    EXPECT_LT(message.size(), 300u);  // a long value is cut in the message
  }
  // The same text in a text file: the same words.
  const std::string text = errorOf("t.xyz", "1 2 3\nabc 0 1\n");
  EXPECT_NE(text.find("t.xyz:2: column 1: 'abc' is not a number; expected a decimal x"), std::string::npos)
      << text;
  // A double field holds 1e-50; nan and inf are holes (dropped and counted) as in binary bodies.
  const std::string path = (dir_ / "ok.pcd").string();
  std::ofstream(path) << asciiPcd("F F F I", "8 8 8 2", "1e-50 nan 3 -7");
  const PointSet set = readPoints(path);
  EXPECT_EQ(set.points.size(), 7u);
  EXPECT_EQ(set.nan_dropped, 1u);
  std::ofstream(path) << asciiPcd("F F F I", "8 8 8 2", "1e-50 2 3 -7");
  EXPECT_EQ(readPoints(path).points[3].x(), 1e-50);
}

// A line of white space (or "\r" alone) in an ASCII body is a point of zeros to PCL's reader: both of our
// paths refuse it at its line, while a truly empty line is skipped by both (fuzz_ascii_pcd found the fast
// reader skipping "  " that the checked path refused).
TEST_F(ReaderLimits, AsciiPcdRowsOfWhiteSpaceAreRefusedByBothPathsEmptyRowsSkipped) {
  const std::string head = header("x y z", "4 4 4", "F F F", "1 1 1", "2", "ascii");
  ReadOptions attributes;  // the checked PCL path (convert)
  attributes.attributes = true;
  for (const std::string blank : {"  ", "\t", "\r", " \r"}) {
    SCOPED_TRACE(::testing::PrintToString(blank));
    const std::string path = (dir_ / "w.pcd").string();
    std::ofstream(path, std::ios::binary) << head << "1 2 3\n" << blank << "\n4 5 6\n";
    for (const ReadOptions& options : {ReadOptions{}, attributes}) {
      try {
        readPoints(path, options);
        ADD_FAILURE() << "read a row of white space";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("w.pcd:11: data row has 0 values; expected 3"),
                  std::string::npos)
            << e.what();
      }
    }
  }
  const std::string path = (dir_ / "e.pcd").string();
  std::ofstream(path, std::ios::binary) << head << "\n1 2 3\r\n\n4 5 6\r\n";
  for (const ReadOptions& options : {ReadOptions{}, attributes}) {
    const PointSet set = readPoints(path, options);
    ASSERT_EQ(set.points.size(), 2u);
    EXPECT_EQ(set.points[1].z(), 6.0);
  }
}

// More than 1000 comment lines before the header read as "no DATA line".
TEST_F(ReaderLimits, ManyCommentLinesInAPcdHeaderAreFine) {
  std::string comments;
  for (int i = 0; i < 5000; ++i) comments += "# comment " + std::to_string(i) + "\n";
  const std::string path = (dir_ / "c.pcd").string();
  std::ofstream(path) << comments << header("x y z", "4 4 4", "F F F", "1 1 1", "3", "ascii")
                      << "1 2 3\n4 5 6\n7 8 9\n";
  EXPECT_EQ(readPoints(path).points.size(), 3u);
  ReadOptions attributes;  // the PCL path (convert) too
  attributes.attributes = true;
  EXPECT_EQ(readPoints(path, attributes).points.size(), 3u);
  std::string keywords;
  for (int i = 0; i < 1100; ++i) keywords += "VERSION 0.7\n";
  EXPECT_NE(errorOf("k.pcd", keywords).find("PCD header has no DATA line"), std::string::npos);
}

// Lone-CR line ends read as "121 columns and no header"; a 10 MB bad field was echoed whole.
TEST_F(ReaderLimits, LoneCarriageReturnsAndHugeFieldsGetClearShortMessages) {
  const std::string cr = errorOf("cr.csv", "1,2,3\r4,5,6\r7,8,9\r");
  EXPECT_NE(cr.find("cr.csv:1: a carriage return (CR) that ends no line: lone-CR line ends"),
            std::string::npos)
      << cr;
  const std::string big = errorOf("big.csv", "x,y,z\n1,2,3\n1,x" + std::string(10000000, '9') + ",3\n");
  EXPECT_NE(
      big.find("big.csv:3: column 3: 'x" + std::string(36, '9') + "...' (10000001 bytes) is not a number"),
      std::string::npos)
      << big.substr(0, 300);
  EXPECT_LT(big.size(), 300u);
  const std::string control = errorOf("ctl.csv",
                                      "1,2,3\n1,2\x7f"
                                      "3,4\n");
  EXPECT_NE(control.find("'2\\x7f3' is not a number"), std::string::npos) << control;
}

}  // namespace
}  // namespace spacecurve::io
