// The environment that runs the q3map2 binary over a disk that fills up or
// is slow under one folder, through the test-only preload library
// tests/support/write_faults_preload.c (WRITE_FAULTS_PRELOAD is its path).
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace q3test {

struct WriteFaultDisk {
    std::filesystem::path folder;  // the files under it are on the faulty disk
    long long failAfterBytes = -1;  // full after this many bytes in all; -1: never
    long delayMs = 0;               // after each write
    std::filesystem::path startedMarker;  // made at the first write, if given
};

inline std::map<std::string, std::string> writeFaultEnvironment(const WriteFaultDisk& d) {
    // The library compares with the path the kernel gives for the open file.
    std::string folder = std::filesystem::weakly_canonical(d.folder).string();
    if (folder.empty() || folder.back() != '/') folder += '/';
    std::map<std::string, std::string> env = {{"LD_PRELOAD", WRITE_FAULTS_PRELOAD}, {"Q3TEST_FAULT_DIR", folder}};
    if (d.failAfterBytes >= 0) env["Q3TEST_FAIL_AFTER_BYTES"] = std::to_string(d.failAfterBytes);
    if (d.delayMs > 0) env["Q3TEST_WRITE_DELAY_MS"] = std::to_string(d.delayMs);
    if (!d.startedMarker.empty()) env["Q3TEST_WRITE_STARTED"] = d.startedMarker.string();
    return env;
}

}  // namespace q3test
