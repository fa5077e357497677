// Support for reporting failed writes: the reason when the failing call did not give one,
// and the end of a process that HDF5 could not finish cleanly.
#pragma once
#include <string>

namespace pbxshock {

// Why writing `bytes` to `path` failed, for a call that set no errno (the MPI-IO layer under
// HDF5 drops it): the file-size limit (ulimit -f), a full file system or a vanished
// directory, each checked directly; "" when none of them explains it.
std::string write_failure_reason(const std::string& path, double bytes);

// After a failed write, HDF5 1.10 cannot close the file: the failed close frees the file's
// state, and the library's shutdown at MPI_Finalize then closes it again and crashes. So such
// a file is left open and this is called: at MPI_Finalize, before HDF5 shuts down (MPI
// deletes MPI_COMM_SELF's attributes last-set first), the process flushes its output and
// ends with exit code 3, the code the driver gives the run error that got it here.
void end_process_before_hdf5_shutdown();

}  // namespace pbxshock
