/* main_pic18.c - PIC18F4550 robot base: clocks, configuration bits,
 * interrupts, main loop and the board.h implementation.
 *
 * Interrupts
 *   high priority: CCP1 / CCP2 compare (servo pulse edges) - nothing else, so
 *                  an edge is only ever delayed by the other channel, whose
 *                  events are half a frame away.
 *   low priority:  INT1 / INT2 (encoders), EUSART receive / transmit.
 * USB is polled from the main loop. */
#include <stdint.h>
#include "pic18.h"
#include "fw_config.h"
#include "hmv_protocol.h"
#include "app.h"
#include "board.h"
#include "servo.h"
#include "encoder.h"
#include "uart_pic18.h"
#if FW_WITH_USB
#include "usb_pic18.h"
#endif

/* 20 MHz crystal / 5 = 4 MHz PLL input -> 96 MHz; CPU 96 / 2 = 48 MHz,
 * USB 96 / 2 = 48 MHz (full speed). */
#pragma config PLLDIV = 5
#pragma config CPUDIV = OSC1_PLL2
#pragma config USBDIV = 2
#pragma config FOSC = HSPLL_HS
#pragma config FCMEN = OFF
#pragma config IESO = OFF
#pragma config PWRT = ON
#pragma config BOR = ON
#pragma config BORV = 3
#pragma config VREGEN = ON
/* Watchdog always on: 4 ms nominal x 32 = 128 ms (min. ~ 100 ms over
 * temperature); the main loop clears it every pass. */
#pragma config WDT = ON
#pragma config WDTPS = 32
#pragma config CCP2MX = ON
#pragma config PBADEN = OFF
#pragma config LPT1OSC = OFF
#pragma config MCLRE = ON
#pragma config STVREN = ON
#pragma config LVP = OFF
#pragma config ICPRT = OFF
#pragma config XINST = OFF
#pragma config DEBUG = OFF
#pragma config CP0 = OFF
#pragma config CP1 = OFF
#pragma config CP2 = OFF
#pragma config CP3 = OFF
#pragma config CPB = OFF
#pragma config CPD = OFF
#pragma config WRT0 = OFF
#pragma config WRT1 = OFF
#pragma config WRT2 = OFF
#pragma config WRT3 = OFF
#pragma config WRTB = OFF
#pragma config WRTC = OFF
#pragma config WRTD = OFF
#pragma config EBTR0 = OFF
#pragma config EBTR1 = OFF
#pragma config EBTR2 = OFF
#pragma config EBTR3 = OFF
#pragma config EBTRB = OFF

/* Link ids given to app_link_init() / board_link_send(). */
#define LINK_UART 0u
#define LINK_USB  1u

static servo_chan_t servo_l;
static servo_chan_t servo_r;
static volatile uint32_t servo_frames;   /* left frames since reset (20 ms each) */
static volatile uint8_t servo_frame_seq; /* low byte of servo_frames, for readers */
static uint16_t ccp_next;                /* scratch of the high ISR */

/* ---- interrupts ------------------------------------------------------------ */
void isr_high(void) __interrupt(1)
{
    if (PIR1bits.CCP1IF) {
        if (SERVO_NEXT_LEVEL(servo_l)) {
            PIN_SERVO_LEFT = 1;
        } else {
            PIN_SERVO_LEFT = 0;
        }
        PIR1bits.CCP1IF = 0;
        if (!servo_l.high) {
            servo_frames++;
            servo_frame_seq++;
        }
        SERVO_EVENT(servo_l, (uint16_t)(CCPR1L | ((uint16_t)CCPR1H << 8)), ccp_next);
        CCPR1H = (uint8_t)(ccp_next >> 8);
        CCPR1L = (uint8_t)ccp_next;
    }
    if (PIR2bits.CCP2IF) {
        if (SERVO_NEXT_LEVEL(servo_r)) {
            PIN_SERVO_RIGHT = 1;
        } else {
            PIN_SERVO_RIGHT = 0;
        }
        PIR2bits.CCP2IF = 0;
        SERVO_EVENT(servo_r, (uint16_t)(CCPR2L | ((uint16_t)CCPR2H << 8)), ccp_next);
        CCPR2H = (uint8_t)(ccp_next >> 8);
        CCPR2L = (uint8_t)ccp_next;
    }
}

void isr_low(void) __interrupt(2)
{
    if (INTCON3bits.INT1IF) {
        INTCON3bits.INT1IF = 0;
        ENC_PULSE(enc_left);
    }
    if (INTCON3bits.INT2IF) {
        INTCON3bits.INT2IF = 0;
        ENC_PULSE(enc_right);
    }
    if (PIR1bits.RCIF) { UART_RX_ISR(); }
    if (PIE1bits.TXIE && PIR1bits.TXIF) { UART_TX_ISR(); }
}

/* ---- board.h ---------------------------------------------------------------- */
void board_servo_power(uint8_t on)
{
    servo_l.enabled = on;
    servo_r.enabled = on;
    if (on) {
        PIN_SERVO_POWER = 1;
    } else {
        PIN_SERVO_POWER = 0;
    }
}

void board_set_pulses_us(uint16_t left_us, uint16_t right_us)
{
    servo_chan_set(&servo_l, servo_us_to_ticks(left_us));
    servo_chan_set(&servo_r, servo_us_to_ticks(right_us));
}

void board_read_encoders(hmv_encoders_t *out)
{
    uint8_t seq;
    uint32_t frames;
    uint16_t rise;
    uint16_t now;
    uint8_t lo;

    /* Time: frames since reset x 20 ms + ticks since this frame started.
     * Re-read if a frame started meanwhile (no need to mask the servo IRQ). */
    do {
        seq = servo_frame_seq;
        frames = servo_frames;
        rise = servo_l.rise;
        lo = TMR1L; /* RD16: reading TMR1L latches TMR1H */
        now = (uint16_t)(lo | ((uint16_t)TMR1H << 8));
    } while (seq != servo_frame_seq);
    out->timestamp_us = frames * (uint32_t)SERVO_FRAME_US + (uint16_t)(now - rise) / SERVO_TICKS_PER_US;

    LOW_IRQ_OFF();
    out->left = enc_left.count;
    out->right = enc_right.count;
    LOW_IRQ_ON();
}

void board_reset_encoders(void)
{
    LOW_IRQ_OFF();
    enc_reset(&enc_left);
    enc_reset(&enc_right);
    LOW_IRQ_ON();
}

void board_link_send(uint8_t link, const uint8_t *data, uint8_t len)
{
#if FW_WITH_USB
    if (link == LINK_USB) {
        usb_cdc_send(data, len);
        return;
    }
#endif
#if FW_WITH_UART
    if (link == LINK_UART) { uart_send(data, len); }
#endif
}

uint8_t board_usb_configured(void)
{
#if FW_WITH_USB
    return usb_configured();
#else
    return 0;
#endif
}

/* ---- set-up -------------------------------------------------------------------- */
static uint8_t reset_cause(void)
{
    uint8_t cause;
    if (!RCONbits.NOT_POR) {
        cause = HMV_RESET_POWER_ON;
    } else if (!RCONbits.NOT_TO) {
        cause = HMV_RESET_WATCHDOG;
    } else if (!RCONbits.NOT_BOR) {
        cause = HMV_RESET_BROWN_OUT;
    } else if (!RCONbits.NOT_RI || (STKPTR & 0xC0u)) {
        cause = HMV_RESET_OTHER;
    } else {
        cause = HMV_RESET_MCLR;
    }
    RCON |= 0x13u;   /* set NOT_POR, NOT_BOR, NOT_RI for the next reset */
    STKPTR &= 0x3Fu; /* clear STKFUL / STKUNF */
    return cause;
}

static void ports_init(void)
{
    /* Wheels stopped at reset: servo power off, signals low. */
    LATD = 0;
    TRISD = 0xF0;  /* RD0..RD3 outputs */
    ADCON1 = 0x0F; /* all analog inputs off */
    CMCON = 0x07;  /* comparators off */
    TRISB |= 0x06; /* RB1, RB2 inputs */
}

static void servo_timer_init(void)
{
    uint16_t w = servo_us_to_ticks(SERVO_NEUTRAL_US);
    T1CON = 0xA0; /* RD16, 1:4 prescaler, internal clock, off */
    TMR1H = 0;
    TMR1L = 0;
    servo_chan_init(&servo_l, 3000u, w);
    servo_chan_init(&servo_r, (uint16_t)(3000u + SERVO_RIGHT_PHASE_TICKS), w);
    T3CON = 0x00; /* CCP1 and CCP2 both use Timer1 */
    CCPR1H = (uint8_t)(3000u >> 8);
    CCPR1L = (uint8_t)(3000u & 0xFFu);
    CCPR2H = (uint8_t)((3000u + SERVO_RIGHT_PHASE_TICKS) >> 8);
    CCPR2L = (uint8_t)((3000u + SERVO_RIGHT_PHASE_TICKS) & 0xFFu);
    CCP1CON = 0x0A; /* compare, software interrupt on match */
    CCP2CON = 0x0A;
    PIR1bits.CCP1IF = 0;
    PIR2bits.CCP2IF = 0;
    IPR1bits.CCP1IP = 1;
    IPR2bits.CCP2IP = 1;
    PIE1bits.CCP1IE = 1;
    PIE2bits.CCP2IE = 1;
    T1CONbits.TMR1ON = 1;
}

static void encoder_irq_init(void)
{
    INTCON2bits.INTEDG1 = 1; /* rising edges */
    INTCON2bits.INTEDG2 = 1;
    INTCON3bits.INT1IP = 0; /* low priority */
    INTCON3bits.INT2IP = 0;
    INTCON3bits.INT1IF = 0;
    INTCON3bits.INT2IF = 0;
    INTCON3bits.INT1IE = 1;
    INTCON3bits.INT2IE = 1;
}

/* ---- transports ------------------------------------------------------------------ */
#if FW_WITH_UART
static app_link_t uart_link;
#endif
#if FW_WITH_USB
static app_link_t usb_link;
void usb_cdc_rx_byte(uint8_t b) { app_link_rx(&usb_link, b); }
#endif

void main(void)
{
    uint8_t seen_seq;
    uint8_t frames;
    uint8_t led_div = 0;
    uint8_t b;
    uint8_t cause;

    cause = reset_cause();
    ports_init();
    app_init(cause, (uint8_t)((FW_WITH_USB ? HMV_TRANSPORT_USB_CDC : 0u) |
                              (FW_WITH_UART ? HMV_TRANSPORT_UART : 0u)));
    servo_timer_init();
    encoder_irq_init();
#if FW_WITH_UART
    app_link_init(&uart_link, LINK_UART);
    uart_init();
#endif
#if FW_WITH_USB
    app_link_init(&usb_link, LINK_USB);
    usb_init();
#endif
    RCONbits.IPEN = 1;
    INTCONbits.GIEH = 1;
    INTCONbits.GIEL = 1;

    seen_seq = servo_frame_seq;
    for (;;) {
        CLRWDT();
#if FW_WITH_UART
        while (uart_getc(&b)) { app_link_rx(&uart_link, b); }
#endif
#if FW_WITH_USB
        usb_poll();
#endif
        frames = (uint8_t)(servo_frame_seq - seen_seq);
        if (frames != 0u) {
            seen_seq = (uint8_t)(seen_seq + frames);
            app_tick((uint16_t)frames * SERVO_FRAME_MS);
#if FW_WITH_UART
            app_link_tick(&uart_link, (uint16_t)frames * SERVO_FRAME_MS);
#endif
#if FW_WITH_USB
            app_link_tick(&usb_link, (uint16_t)frames * SERVO_FRAME_MS);
#endif
            led_div = (uint8_t)(led_div + frames);
            if (led_div >= 25u) {
                led_div = 0;
                __asm__("btg _LATD, 3, 0"); /* atomic: the servo ISR also writes LATD */
            }
        }
    }
}
