#pragma once
// FUSION_INLINE: forces inlining of the small hot-path helpers of the filters and of the Q<F>
// operators, also at -Os (the firmware's build type), where GCC would otherwise call them.
#if defined(__GNUC__)
#define FUSION_INLINE inline __attribute__((always_inline))
#else
#define FUSION_INLINE inline
#endif
