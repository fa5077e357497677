// PBX_SKIP_UNDER_ASAN(why): skips the calling test in the sanitize flavour (ASan + UBSan,
// docs/building.md), for a few long physics regressions that the OpenMP and Serial flavours
// run in full: under ASan they would cost minutes each of CI's 90 (docs/building.md, "How long
// CI takes"), and lighter tests exercise the same kernels there.
#pragma once
#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define PBX_SKIP_UNDER_ASAN(why) GTEST_SKIP() << "skipped under ASan: " << why
#else
#define PBX_SKIP_UNDER_ASAN(why) static_cast<void>(0)
#endif
