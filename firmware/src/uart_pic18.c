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

uint8_t uart_getc(uint8_t *b)
{
    if (uart_rx_head == uart_rx_tail) { return 0; }
    *b = uart_rx_buf[uart_rx_tail & (UART_RX_SIZE - 1u)];
    uart_rx_tail++;
    return 1;
}

void uart_send(const uint8_t *data, uint8_t len)
{
    uint8_t i;
    for (i = 0; i < len; i++) {
        /* The TX interrupt drains the ring: at most a frame's time (2.6 ms at
         * 115200) for a reply; the watchdog is not cleared here. */
        while ((uint8_t)(uart_tx_head - uart_tx_tail) >= UART_TX_SIZE) {}
        uart_tx_buf[uart_tx_head & (UART_TX_SIZE - 1u)] = data[i];
        uart_tx_head++;
        PIE1bits.TXIE = 1;
    }
}
