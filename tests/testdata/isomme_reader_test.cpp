// Tests sim/testdata/isomme_reader.cpp on a real ISO-MME channel (pyisomme's test.001 / test.CHN,
// copied from the shared reference data) and on a hand-written container (tests/data/testdata/sled).
#include "sim/testdata/isomme_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include "sim/core/error.h"
#include "sim/core/units.h"
#include "sim/criteria/cfc_filter.h"
#include "sim/criteria/peak.h"
#include "sim/testdata/overlay.h"

namespace sim {
namespace {

const std::string kDir = std::string(SEATSIM_TEST_DATA_DIR) + "/testdata/";

TEST(IsoMmeReader, ReadsRealChannelFile) {
  const TestSignal s = read_isomme_channel(kDir + "test.001");
  EXPECT_EQ(s.name, "24NECKUP00P2MOZP");
  EXPECT_EQ(s.description, "Neck Upper Moment Z, IDN P1.5");
  EXPECT_EQ(s.unit, "N*m");
  ASSERT_EQ(s.values.size(), 6000u);
  EXPECT_DOUBLE_EQ(s.time.front(), -0.1);
  EXPECT_NEAR(s.time.back(), 0.4999, 1e-12);
  EXPECT_FALSE(s.recorded_cfc.has_value());  // "Channel frequency class :NOVALUE", code letter P (prefilter)
  EXPECT_DOUBLE_EQ(s.values.front(), -6.774550E-4);
  // The header's own "First global maximum/minimum value" and times agree with the samples.
  const WindowResult hi = peak_max(s.time, s.values), lo = peak_min(s.time, s.values);
  EXPECT_DOUBLE_EQ(hi.value, 2.171756);
  EXPECT_NEAR(hi.t_start, 0.1417, 1e-12);
  EXPECT_DOUBLE_EQ(lo.value, -1.540194);
  EXPECT_NEAR(lo.t_start, 0.0331, 1e-12);
}

TEST(IsoMmeReader, ReportsPeakFilteredAndUnfiltered) {
  const TestSignal s = read_isomme_channel(kDir + "test.001");
  const double raw = peak_abs(s.time, s.values).value;
  const std::vector<double> f600 = filtered_values(s, Cfc::k600);
  const std::vector<double> f60 = filtered_values(s, Cfc::k60);
  const double p600 = peak_abs(s.time, f600).value, p60 = peak_abs(s.time, f60).value;
  std::cout << "24NECKUP00P2MOZP peak |Mz|: raw " << raw << " N*m, CFC 600 " << p600 << " N*m, CFC 60 " << p60
            << " N*m\n";
  // Low-pass filtering a raw (2 kHz pre-filtered) record cannot raise its peak much and lowers it
  // as the class drops; the CFC 600 peak stays within 20 % of the raw one for this slow neck moment.
  EXPECT_LE(p600, raw * 1.01);
  EXPECT_LE(p60, p600 * 1.01);
  EXPECT_GT(p600, 0.8 * raw);
}

TEST(IsoMmeReader, ChannelListAndNumberMismatch) {
  const IsoMmeChannelList list = read_isomme_channel_list(kDir + "test.CHN");
  EXPECT_EQ(list.declared_count, 79);
  EXPECT_EQ(list.codes.size(), 79u);
  EXPECT_EQ(list.codes.at(1), "M0MBARLEMIUPACXP");
  EXPECT_EQ(list.codes.at(79), "24NECKUP00P2MOZP");
  // Upper-case .CHN: the list calls .001 channel 001 (M0MBAR...), the file holds channel 079.
  const TestData d = read_isomme_test(kDir + "test.CHN");
  ASSERT_EQ(d.signals.size(), 1u);
  EXPECT_EQ(d.signals[0].name, "24NECKUP00P2MOZP");
  bool mismatch_noted = false, missing_noted = false;
  for (const std::string& n : d.notes) {
    mismatch_noted = mismatch_noted || n.find("M0MBARLEMIUPACXP") != std::string::npos;
    missing_noted = missing_noted || n.find("78 of 79") != std::string::npos;
  }
  EXPECT_TRUE(mismatch_noted);
  EXPECT_TRUE(missing_noted);
}

TEST(IsoMmeReader, ReadsWholeContainerInSi) {
  const TestData d = read_test_data(kDir + "sled/sled.mme");
  ASSERT_EQ(d.signals.size(), 3u);
  EXPECT_TRUE(d.notes.empty());
  const TestSignal* head = d.find("11HEAD0000H3ACXP");
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(head->unit, "m/s^2");
  // 50 g at t = 20 ms (sample 300): "g" is standard gravity.
  EXPECT_NEAR(head->values[300], 50.0 * kStandardGravity, 1e-4);
  const TestSignal* lumbar = d.find("11LUSP0000H3FOZP");
  EXPECT_EQ(lumbar->unit, "N");
  EXPECT_NEAR(peak_min(lumbar->time, lumbar->values).value, -7500.0, 1e-3);  // kN -> N
}

// A scratch directory with one file, removed at the end of the test.
class ScratchFile {
 public:
  ScratchFile(const std::string& name, const std::string& text)
      : path_(std::filesystem::temp_directory_path() / ("seatsim_testdata_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path_) << text;
  }
  ~ScratchFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

std::string channel_header(int count) {
  return "Channel code                :11HEAD0000H3ACXA\n"
         "Unit                        :m/s**2\n"
         "Sampling interval           :0.0001\n"
         "Time of first sample        :0\n"
         "Number of samples           :" + std::to_string(count) + "\n";
}

std::string error_of(const std::string& path) {
  try {
    read_isomme_channel(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(IsoMmeReader, BadAndTruncatedFilesNameFileAndLine) {
  const ScratchFile truncated("trunc.001", channel_header(4) + "1.0\n2.0\n");
  const std::string t = error_of(truncated.path());
  EXPECT_NE(t.find(truncated.path() + ":7"), std::string::npos) << t;  // after the last line read
  EXPECT_NE(t.find("truncated: 2 of 4"), std::string::npos) << t;
  const ScratchFile novalue("novalue.001", channel_header(3) + "1.0\nNOVALUE\n3.0\n");
  const std::string n = error_of(novalue.path());
  EXPECT_NE(n.find(novalue.path() + ":7"), std::string::npos) << n;
  EXPECT_NE(n.find("'NOVALUE' is not a number"), std::string::npos) << n;
  const ScratchFile no_interval("nodt.001", "Channel code :X\nUnit :N\nSampling interval :NOVALUE\n"
                                            "Time of first sample :0\nNumber of samples :1\n1\n");
  EXPECT_NE(error_of(no_interval.path()).find("Sampling interval: required field is NOVALUE"), std::string::npos);
  const ScratchFile bad_unit("unit.001", "Channel code :X\nUnit :furlong\nSampling interval :1e-4\n"
                                         "Time of first sample :0\nNumber of samples :1\n1\n");
  EXPECT_NE(error_of(bad_unit.path()).find(":2: Unit: unknown unit 'furlong'"), std::string::npos)
      << error_of(bad_unit.path());
  const ScratchFile too_many("long.001", channel_header(1) + "1.0\n2.0\n");
  EXPECT_NE(error_of(too_many.path()).find("more samples"), std::string::npos);
  EXPECT_THROW(read_isomme_channel(kDir + "does_not_exist.001"), InputError);
}

// "Number of samples :1000000000" used to reserve 8 GB before a sample was read (std::bad_alloc
// escaped seatsim criteria and correlate). The count is checked against the bytes that follow the
// header (a sample takes at least two: a digit and a line end) and against the stated maximum.
TEST(IsoMmeReader, DeclaredSampleCountIsCheckedBeforeAllocating) {
  for (const int count : {1000000000, 999999999}) {
    const ScratchFile f("huge.001", channel_header(count) + "1.0\n2.0\n");
    const std::string e = error_of(f.path());
    EXPECT_NE(e.find(f.path() + ":5: Number of samples: "), std::string::npos) << e;
    EXPECT_NE(e.find("declares " + std::to_string(count) + " samples, but only 8 bytes follow the header"),
              std::string::npos) << e;
  }
  // Above the limit in a file that could hold it (sparse: the size check passes, nothing is read).
  const ScratchFile over("over.001", channel_header(30000000) + "1\n");
  std::filesystem::resize_file(over.path(), 70'000'000);
  EXPECT_NE(error_of(over.path()).find("expected at most 20000000"), std::string::npos) << error_of(over.path());
  const ScratchFile frac("frac.001", "Channel code :X\nUnit :N\nSampling interval :1e-4\nTime of first sample :0\n"
                                     "Number of samples :2.5\n1\n2\n");
  EXPECT_NE(error_of(frac.path()).find(":5: Number of samples: expected a whole number"), std::string::npos)
      << error_of(frac.path());
  // Exactly as many bytes as the count needs is fine: "1\n2" holds two samples in 3 bytes.
  const ScratchFile tight("tight.001", channel_header(2) + "1\n2");
  EXPECT_EQ(read_isomme_channel(tight.path()).values.size(), 2u);
}

TEST(IsoMmeReader, ChannelCountsAreBounded) {
  const ScratchFile many("many.chn", "Number of channels :1000000000\nName of channel 001 :X\n");
  try {
    read_isomme_channel_list(many.path());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(many.path() + ":1: Number of channels: expected a whole number from 0 to 999"),
              std::string::npos) << e.what();
  }
  const ScratchFile number("number.chn", "Number of channels :1\nName of channel 1000000000 :X\n");
  EXPECT_THROW(read_isomme_channel_list(number.path()), InputError);
}

// Invalid UTF-8 or NUL in a channel code (or anywhere in the file) used to reach the JSON output
// and abort it (type_error 316).
TEST(IsoMmeReader, InvalidUtf8AndNulAreErrorsWithByteOffset) {
  const ScratchFile code("code.001", "Channel code :11HEAD\xFF\xFE\xFD\n" + channel_header(1).substr(channel_header(1).find('\n') + 1) + "1\n");
  EXPECT_NE(error_of(code.path()).find(code.path() + ":1:21: invalid UTF-8: byte 0xFF at byte offset 20 of the file"),
            std::string::npos) << error_of(code.path());
  const ScratchFile nul("nul.001", channel_header(2) + std::string("1\n\0\n", 4));
  EXPECT_NE(error_of(nul.path()).find(":7:1: NUL byte at byte offset"), std::string::npos) << error_of(nul.path());
  const ScratchFile list("bad.chn", "Number of channels :1\nName of channel 001 :A\xED\xA0\x80\n");
  EXPECT_THROW(read_isomme_channel_list(list.path()), InputError);
}

}  // namespace
}  // namespace sim
