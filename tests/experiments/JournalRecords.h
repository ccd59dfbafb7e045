#pragma once
// The sample journal read with its layout (SampleJournal.h), independently
// of SampleJournal, so that the tests of resuming do not take its word: a
// 28-byte header, then one record per finished sample, [u32 point, u32
// sample, u64 length, payload, u64 checksum].
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hopperlab::testing {

// Where each whole record ends, in file order; a torn last one is not listed.
inline std::vector<std::size_t> journalRecordEnds(const std::filesystem::path& journal) {
    std::ifstream in(journal, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::vector<std::size_t> ends;
    std::size_t at = 28;
    while (at + 16 <= bytes.size()) {
        std::uint64_t length = 0;
        std::memcpy(&length, bytes.data() + at + 8, 8);
        if (at + 16 + length + 8 > bytes.size()) break;
        at += 16 + length + 8;
        ends.push_back(at);
    }
    return ends;
}

inline int wholeJournalRecords(const std::filesystem::path& journal) {
    return int(journalRecordEnds(journal).size());
}

// Cuts a journal after its first `keep` whole records: the journal of a run
// stopped there (without killing one).
inline void keepJournalRecords(const std::filesystem::path& journal, int keep) {
    const std::size_t end = keep == 0 ? 28 : journalRecordEnds(journal).at(std::size_t(keep) - 1);
    std::filesystem::resize_file(journal, end);
}

}  // namespace hopperlab::testing
