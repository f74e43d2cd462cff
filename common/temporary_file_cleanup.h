#pragma once

#include <string>

namespace kitchensim {

/// Makes SIGINT, SIGTERM and SIGHUP remove every temporary output file still open
/// (AtomicFile's), then end the process as the signal would have (its exit status names the
/// signal). Call once from main(); without it a killed process leaves its temporary files for
/// the next run into the same place to reuse.
void InstallTemporaryFileCleanup();

namespace internal {

/// Adds a temporary file to what a signal removes. Returns its slot, or -1 when all slots are
/// taken (the file is then only reused, not removed, after a kill). Thread-safe.
int RegisterTemporaryFile(const std::string& path);
/// Takes a slot out again (before the file is renamed or removed). Thread-safe; -1 is ignored.
void UnregisterTemporaryFile(int slot);

}  // namespace internal
}  // namespace kitchensim
