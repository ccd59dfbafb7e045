#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace hopperlab::testing {

// A fresh, empty folder for one test, removed when the test ends, pass or
// fail. Its name holds `what`, this process and the running test, so tests
// run side by side (ctest -j) never share one, and a crashed run's leftovers
// are cleared by the next. Usable wherever a path is: `dir / "out"`.
class ScratchFolder {
public:
    explicit ScratchFolder(const std::string& what) {
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = "hopperlab-" + what + "-" + std::to_string(::getpid());
        if (test) name += std::string("-") + test->test_suite_name() + "-" + test->name();
        for (char& c : name)
            if (c == '/') c = '_';  // parameterised tests: "Suite/0"
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }
    operator const std::filesystem::path&() const { return path_; }
    std::filesystem::path operator/(const std::filesystem::path& p) const { return path_ / p; }
    std::string string() const { return path_.string(); }

private:
    std::filesystem::path path_;
};

}  // namespace hopperlab::testing
