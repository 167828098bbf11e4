/* uart_pic18.h - interrupt-driven EUSART transport, 115200 8N1. */
#ifndef HMV_UART_PIC18_H
#define HMV_UART_PIC18_H
#include <stdint.h>

#define UART_RX_SIZE 32u /* power of two */
#define UART_TX_SIZE 64u /* power of two */

extern volatile uint8_t uart_rx_buf[UART_RX_SIZE];
extern volatile uint8_t uart_rx_head; /* written by the ISR */
extern volatile uint8_t uart_rx_tail; /* written by main    */
extern volatile uint8_t uart_tx_buf[UART_TX_SIZE];
extern volatile uint8_t uart_tx_head; /* written by main    */
extern volatile uint8_t uart_tx_tail; /* written by the ISR */
extern volatile uint8_t uart_rx_overruns;

void uart_init(void);
/* 1 and *b set if a byte was received. */
uint8_t uart_getc(uint8_t *b);
void uart_send(const uint8_t *data, uint8_t len);

/* Interrupt-side handlers, statement macros (the ISR makes no calls). */
#define UART_RX_ISR()                                                                                        \
    do {                                                                                                     \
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

#endif
