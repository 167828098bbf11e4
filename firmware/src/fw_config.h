/* fw_config.h - build-time constants of the harmonav robot-base firmware. */
#ifndef HMV_FW_CONFIG_H
#define HMV_FW_CONFIG_H

#define FW_VERSION_MAJOR 2u
#define FW_VERSION_MINOR 1u

/* Clock: 20 MHz crystal -> PLL 96 MHz -> CPU 48 MHz, 12 MIPS. */
#define FW_FOSC_HZ 48000000UL
#define FW_FCY_HZ  (FW_FOSC_HZ / 4UL)

/* Servo timing. Timer1 runs from Fosc/4 with a 1:4 prescaler: 3 MHz,
 * 1 tick = 1/3 us, so 1 us of pulse width is exactly 3 ticks. */
#define SERVO_TICKS_PER_US      3u
#define SERVO_NEUTRAL_US        1500u  /* [us] wheel stopped        */
#define SERVO_MIN_US            1000u  /* [us] full speed one way   */
#define SERVO_MAX_US            2000u  /* [us] full speed other way */
#define SERVO_FRAME_US          20000u /* [us] pulse period         */
#define SERVO_FRAME_TICKS       60000u /* SERVO_FRAME_US * 3        */
#define SERVO_RIGHT_PHASE_TICKS 30000u /* right pulses start 10 ms after left */
#define SERVO_FRAME_MS          20u

/* The firmware's clock: Timer1 ticks counted from reset in 32 bits (wraps
 * after 1431 s); the application's times are in these ticks (board_now()). */
#define FW_TICKS_PER_MS 3000UL

/* The two servos are mounted mirrored: for the robot to go forward the left
 * servo turns one way and the right one the other. A positive speed command
 * always means "this wheel drives the robot forward". */
#ifndef SERVO_LEFT_REVERSED
#define SERVO_LEFT_REVERSED 0u
#endif
#ifndef SERVO_RIGHT_REVERSED
#define SERVO_RIGHT_REVERSED 1u
#endif

/* Transports built in (HMV_TRANSPORT_* bits). */
#ifndef FW_WITH_USB
#define FW_WITH_USB 1
#endif
#ifndef FW_WITH_UART
#define FW_WITH_UART 1
#endif

#endif
