/* uart_pic18.c - interrupt-driven EUSART transport (see uart_pic18.h). */
#include "pic18.h"
#include "uart_pic18.h"

volatile uint8_t uart_rx_buf[UART_RX_SIZE];
volatile uint8_t uart_rx_head;
volatile uint8_t uart_rx_tail;
volatile uint8_t uart_tx_buf[UART_TX_SIZE];
volatile uint8_t uart_tx_head;
volatile uint8_t uart_tx_tail;
volatile uint16_t uart_rx_overruns;
volatile uint16_t uart_rx_stamp;
volatile uint8_t uart_tmp;
volatile uint8_t uart_stamp_lo;
volatile uint8_t uart_stamp_hi;

/* 115200 baud at Fosc = 48 MHz: BRG16 = 1, BRGH = 1,
 * SPBRG = Fosc / (4 * 115200) - 1 = 103 -> 115385 baud (+0.16 %). */
#define UART_SPBRG 103u

void uart_init(void)
{
    uart_rx_head = uart_rx_tail = 0;
    uart_tx_head = uart_tx_tail = 0;
    uart_rx_overruns = 0;
    TRISCbits.TRISC7 = 1;
    TRISCbits.TRISC6 = 0;
    BAUDCON = 0x08; /* BRG16 */
    SPBRGH = 0;
    SPBRG = UART_SPBRG;
    TXSTA = 0x24; /* TXEN | BRGH, asynchronous */
    RCSTA = 0x90; /* SPEN | CREN */
    IPR1bits.RCIP = 0;
    IPR1bits.TXIP = 0;
    PIE1bits.RCIE = 1;
}

void uart_send(const uint8_t HMV_NEAR *data, uint8_t len)
{
    uint8_t head = uart_tx_head;
    if (len == 0u) { return; }
    do {
        /* The TX interrupt drains the ring: at most a frame's time (2.6 ms at
         * 115200) for a reply; the watchdog is not cleared here. */
        if ((uint8_t)(head - uart_tx_tail) >= UART_TX_SIZE) {
            PIE1bits.TXIE = 1;
            while ((uint8_t)(head - uart_tx_tail) >= UART_TX_SIZE) {}
        }
        uart_tx_buf[head & (UART_TX_SIZE - 1u)] = *data++;
        head++;
        uart_tx_head = head;
    } while (--len != 0u);
    PIE1bits.TXIE = 1;
}
