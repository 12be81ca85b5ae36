#pragma once
// Helpers shared by the test binaries that work on files: a temporary folder per test,
// and whole-file reading and writing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace swf::test {

// <tmp>/swfTest_<suite>_<test>_<pid>, emptied before and removed after the test. path() is
// that folder, or its subfolder `sub` (created) when one is given: some writers take a
// name from their folder (the .pvd from the case's).
class TempDir
{
public:
    explicit TempDir(const std::string& sub = "")
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = std::filesystem::temp_directory_path() /
                ("swfTest_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(root_);
        path_ = sub.empty() ? root_ : root_ / sub;
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::error_code ec; std::filesystem::remove_all(root_, ec); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    const std::filesystem::path& root() const { return root_; }

private:
    std::filesystem::path root_, path_;
};

inline std::string readFile(const std::filesystem::path& p)
{
    std::ifstream is(p, std::ios::binary);
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

// Writes `text` to p, creating its folder if needed.
inline void writeFile(const std::filesystem::path& p, const std::string& text)
{
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
    std::ofstream os(p, std::ios::binary);
    os << text;
}

} // namespace swf::test
