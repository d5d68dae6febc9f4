# Pure arithmetic behind the STM32 clock trees, USART baud rates and the SysTick time base.
project_add_gtest(stm32_math_tests SOURCES test_clock_math.cpp test_usart_math.cpp
                  test_systick_math.cpp LIBS mpu6050_attitude::hal)
