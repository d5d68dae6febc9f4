#include "hal/stm32f1/flash.hpp"

namespace hal::stm32 {

// The part's page 63 over the real controller, instantiated in the target library: the image's
// warnings and -Werror apply to it, and its size can be read from this object. The board's own
// use instantiates the same code (the linker keeps one copy).
template class flash::Region<stm32f1::FlashPage63Policy, flash::MmioAccess>;

} // namespace hal::stm32
