/* uart_pic18.h - interrupt-driven EUSART transport, 115200 8N1. */
#ifndef HMV_UART_PIC18_H
#define HMV_UART_PIC18_H
#include <stdint.h>
#include "hmv_protocol.h"

/* Receive ring: a power of two. Its size covers the bytes that arrive while
 * a main-loop pass is busy with a reply (see docs/firmware.md, Measurements). */
#define UART_RX_SIZE 64u
#define UART_TX_SIZE 64u /* power of two */

extern volatile uint8_t uart_rx_buf[UART_RX_SIZE];
extern volatile uint8_t uart_rx_head; /* written by the ISR */
extern volatile uint8_t uart_rx_tail; /* written by main    */
extern volatile uint8_t uart_tx_buf[UART_TX_SIZE];
extern volatile uint8_t uart_tx_head; /* written by main    */
extern volatile uint8_t uart_tx_tail; /* written by the ISR */
extern volatile uint16_t uart_rx_overruns; /* bytes lost: ring full or EUSART overrun */
extern volatile uint16_t uart_rx_stamp;    /* Timer1 at the newest received byte */

void uart_init(void);
/* The main loop takes received bytes straight from the ring (no call per
 * byte): uart_rx_buf[uart_rx_tail & (UART_RX_SIZE - 1)], then uart_rx_tail++. */
void uart_send(const uint8_t HMV_NEAR *data, uint8_t len);

/* Interrupt-side handlers, statement macros (the ISR makes no calls). */
#define UART_RX_ISR()                                                                                        \
    do {                                                                                                     \
        do { /* Timer1 in two 8-bit reads, again if TMR1H moved in between (see tmr1()) */                 \
            uart_stamp_hi = TMR1H;                                                                           \
            uart_stamp_lo = TMR1L;                                                                           \
        } while (uart_stamp_hi != TMR1H);                                                                    \
        uart_rx_stamp = (uint16_t)(uart_stamp_lo | ((uint16_t)uart_stamp_hi << 8));                          \
        if (RCSTAbits.OERR) {                                                                                \
            RCSTAbits.CREN = 0;                                                                              \
            RCSTAbits.CREN = 1;                                                                              \
            uart_rx_overruns++;                                                                              \
        }                                                                                                    \
        if ((uint8_t)(uart_rx_head - uart_rx_tail) < UART_RX_SIZE) {                                         \
            uart_rx_buf[uart_rx_head & (UART_RX_SIZE - 1u)] = RCREG;                                         \
            uart_rx_head++;                                                                                  \
        } else {                                                                                             \
            uart_tmp = RCREG;                                                                                \
            uart_rx_overruns++;                                                                              \
        }                                                                                                    \
    } while (0)

#define UART_TX_ISR()                                                                                        \
    do {                                                                                                     \
        if (uart_tx_head != uart_tx_tail) {                                                                  \
            TXREG = uart_tx_buf[uart_tx_tail & (UART_TX_SIZE - 1u)];                                         \
            uart_tx_tail++;                                                                                  \
        } else {                                                                                             \
            PIE1bits.TXIE = 0;                                                                               \
        }                                                                                                    \
    } while (0)

extern volatile uint8_t uart_tmp;
extern volatile uint8_t uart_stamp_lo;
extern volatile uint8_t uart_stamp_hi;

#endif
