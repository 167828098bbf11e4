;--------------------------------------------------------
; File Created by SDCC : free open source ANSI-C Compiler
; Version 4.2.0 #13081 (Linux)
;--------------------------------------------------------
; PIC16 port for the Microchip 16-bit core micros
;--------------------------------------------------------
	list	p=18f4550
	radix	dec


;--------------------------------------------------------
; public variables in this module
;--------------------------------------------------------
	global	_uart_tmp
	global	_uart_rx_overruns
	global	_uart_init
	global	_uart_getc
	global	_uart_send
	global	_uart_rx_buf
	global	_uart_rx_head
	global	_uart_rx_tail
	global	_uart_tx_buf
	global	_uart_tx_head
	global	_uart_tx_tail

;--------------------------------------------------------
; extern variables in this module
;--------------------------------------------------------
	extern	__gptrput1
	extern	__gptrget1
	extern	_SPPCFGbits
	extern	_SPPEPSbits
	extern	_SPPCONbits
	extern	_UFRMLbits
	extern	_UFRMHbits
	extern	_UIRbits
	extern	_UIEbits
	extern	_UEIRbits
	extern	_UEIEbits
	extern	_USTATbits
	extern	_UCONbits
	extern	_UADDRbits
	extern	_UCFGbits
	extern	_UEP0bits
	extern	_UEP1bits
	extern	_UEP2bits
	extern	_UEP3bits
	extern	_UEP4bits
	extern	_UEP5bits
	extern	_UEP6bits
	extern	_UEP7bits
	extern	_UEP8bits
	extern	_UEP9bits
	extern	_UEP10bits
	extern	_UEP11bits
	extern	_UEP12bits
	extern	_UEP13bits
	extern	_UEP14bits
	extern	_UEP15bits
	extern	_PORTAbits
	extern	_PORTBbits
	extern	_PORTCbits
	extern	_PORTDbits
	extern	_PORTEbits
	extern	_LATAbits
	extern	_LATBbits
	extern	_LATCbits
	extern	_LATDbits
	extern	_LATEbits
	extern	_DDRAbits
	extern	_TRISAbits
	extern	_DDRBbits
	extern	_TRISBbits
	extern	_DDRCbits
	extern	_TRISCbits
	extern	_DDRDbits
	extern	_TRISDbits
	extern	_DDREbits
	extern	_TRISEbits
	extern	_OSCTUNEbits
	extern	_PIE1bits
	extern	_PIR1bits
	extern	_IPR1bits
	extern	_PIE2bits
	extern	_PIR2bits
	extern	_IPR2bits
	extern	_EECON1bits
	extern	_RCSTAbits
	extern	_TXSTAbits
	extern	_T3CONbits
	extern	_CMCONbits
	extern	_CVRCONbits
	extern	_CCP1ASbits
	extern	_ECCP1ASbits
	extern	_CCP1DELbits
	extern	_ECCP1DELbits
	extern	_BAUDCONbits
	extern	_BAUDCTLbits
	extern	_CCP2CONbits
	extern	_CCP1CONbits
	extern	_ECCP1CONbits
	extern	_ADCON2bits
	extern	_ADCON1bits
	extern	_ADCON0bits
	extern	_SSPCON2bits
	extern	_SSPCON1bits
	extern	_SSPSTATbits
	extern	_T2CONbits
	extern	_T1CONbits
	extern	_RCONbits
	extern	_WDTCONbits
	extern	_HLVDCONbits
	extern	_LVDCONbits
	extern	_OSCCONbits
	extern	_T0CONbits
	extern	_STATUSbits
	extern	_INTCON3bits
	extern	_INTCON2bits
	extern	_INTCONbits
	extern	_STKPTRbits
	extern	_SPPDATA
	extern	_SPPCFG
	extern	_SPPEPS
	extern	_SPPCON
	extern	_UFRM
	extern	_UFRML
	extern	_UFRMH
	extern	_UIR
	extern	_UIE
	extern	_UEIR
	extern	_UEIE
	extern	_USTAT
	extern	_UCON
	extern	_UADDR
	extern	_UCFG
	extern	_UEP0
	extern	_UEP1
	extern	_UEP2
	extern	_UEP3
	extern	_UEP4
	extern	_UEP5
	extern	_UEP6
	extern	_UEP7
	extern	_UEP8
	extern	_UEP9
	extern	_UEP10
	extern	_UEP11
	extern	_UEP12
	extern	_UEP13
	extern	_UEP14
	extern	_UEP15
	extern	_PORTA
	extern	_PORTB
	extern	_PORTC
	extern	_PORTD
	extern	_PORTE
	extern	_LATA
	extern	_LATB
	extern	_LATC
	extern	_LATD
	extern	_LATE
	extern	_DDRA
	extern	_TRISA
	extern	_DDRB
	extern	_TRISB
	extern	_DDRC
	extern	_TRISC
	extern	_DDRD
	extern	_TRISD
	extern	_DDRE
	extern	_TRISE
	extern	_OSCTUNE
	extern	_PIE1
	extern	_PIR1
	extern	_IPR1
	extern	_PIE2
	extern	_PIR2
	extern	_IPR2
	extern	_EECON1
	extern	_EECON2
	extern	_EEDATA
	extern	_EEADR
	extern	_RCSTA
	extern	_TXSTA
	extern	_TXREG
	extern	_RCREG
	extern	_SPBRG
	extern	_SPBRGH
	extern	_T3CON
	extern	_TMR3
	extern	_TMR3L
	extern	_TMR3H
	extern	_CMCON
	extern	_CVRCON
	extern	_CCP1AS
	extern	_ECCP1AS
	extern	_CCP1DEL
	extern	_ECCP1DEL
	extern	_BAUDCON
	extern	_BAUDCTL
	extern	_CCP2CON
	extern	_CCPR2
	extern	_CCPR2L
	extern	_CCPR2H
	extern	_CCP1CON
	extern	_ECCP1CON
	extern	_CCPR1
	extern	_CCPR1L
	extern	_CCPR1H
	extern	_ADCON2
	extern	_ADCON1
	extern	_ADCON0
	extern	_ADRES
	extern	_ADRESL
	extern	_ADRESH
	extern	_SSPCON2
	extern	_SSPCON1
	extern	_SSPSTAT
	extern	_SSPADD
	extern	_SSPBUF
	extern	_T2CON
	extern	_PR2
	extern	_TMR2
	extern	_T1CON
	extern	_TMR1
	extern	_TMR1L
	extern	_TMR1H
	extern	_RCON
	extern	_WDTCON
	extern	_HLVDCON
	extern	_LVDCON
	extern	_OSCCON
	extern	_T0CON
	extern	_TMR0
	extern	_TMR0L
	extern	_TMR0H
	extern	_STATUS
	extern	_FSR2L
	extern	_FSR2H
	extern	_PLUSW2
	extern	_PREINC2
	extern	_POSTDEC2
	extern	_POSTINC2
	extern	_INDF2
	extern	_BSR
	extern	_FSR1L
	extern	_FSR1H
	extern	_PLUSW1
	extern	_PREINC1
	extern	_POSTDEC1
	extern	_POSTINC1
	extern	_INDF1
	extern	_WREG
	extern	_FSR0L
	extern	_FSR0H
	extern	_PLUSW0
	extern	_PREINC0
	extern	_POSTDEC0
	extern	_POSTINC0
	extern	_INDF0
	extern	_INTCON3
	extern	_INTCON2
	extern	_INTCON
	extern	_PROD
	extern	_PRODL
	extern	_PRODH
	extern	_TABLAT
	extern	_TBLPTR
	extern	_TBLPTRL
	extern	_TBLPTRH
	extern	_TBLPTRU
	extern	_PC
	extern	_PCL
	extern	_PCLATH
	extern	_PCLATU
	extern	_STKPTR
	extern	_TOS
	extern	_TOSL
	extern	_TOSH
	extern	_TOSU

;--------------------------------------------------------
;	Equates to used internal registers
;--------------------------------------------------------
STATUS	equ	0xfd8
WREG	equ	0xfe8
FSR0L	equ	0xfe9
FSR0H	equ	0xfea
FSR1L	equ	0xfe1
FSR2L	equ	0xfd9
INDF0	equ	0xfef
POSTDEC1	equ	0xfe5
PREINC1	equ	0xfe4
PLUSW2	equ	0xfdb
PRODL	equ	0xff3


; Internal registers
.registers	udata_ovr	0x0000
r0x00	res	1
r0x01	res	1
r0x02	res	1
r0x03	res	1
r0x04	res	1
r0x05	res	1
r0x06	res	1
r0x07	res	1
r0x08	res	1
r0x09	res	1

udata_uart_pic18_0	udata
_uart_rx_overruns	res	1

udata_uart_pic18_1	udata
_uart_tmp	res	1

udata_uart_pic18_2	udata
_uart_rx_tail	res	1

udata_uart_pic18_3	udata
_uart_rx_head	res	1

udata_uart_pic18_4	udata
_uart_tx_tail	res	1

udata_uart_pic18_5	udata
_uart_tx_head	res	1

udata_uart_pic18_6	udata
_uart_rx_buf	res	32

udata_uart_pic18_7	udata
_uart_tx_buf	res	64

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; I code from now on!
; ; Starting pCode block
S_uart_pic18__uart_send	code
_uart_send:
;	.line	45; src/uart_pic18.c	void uart_send(const uint8_t *data, uint8_t len)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, POSTDEC1
	MOVFF	r0x07, POSTDEC1
	MOVFF	r0x08, POSTDEC1
	MOVFF	r0x09, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	48; src/uart_pic18.c	for (i = 0; i < len; i++) {
	CLRF	r0x04
_00129_DS_:
	MOVF	r0x03, W
	SUBWF	r0x04, W
	BC	_00131_DS_
_00124_DS_:
	BANKSEL	_uart_tx_tail
;	.line	49; src/uart_pic18.c	while ((uint8_t)(uart_tx_head - uart_tx_tail) >= UART_TX_SIZE) {
	MOVF	_uart_tx_tail, W, B
	BANKSEL	_uart_tx_head
	SUBWF	_uart_tx_head, W, B
	MOVWF	r0x05
	MOVLW	0x40
	SUBWF	r0x05, W
	BNC	_00126_DS_
	clrwdt
	BRA	_00124_DS_
_00126_DS_:
;	.line	52; src/uart_pic18.c	uart_tx_buf[uart_tx_head & (UART_TX_SIZE - 1u)] = data[i];
	MOVLW	0x3f
	BANKSEL	_uart_tx_head
	ANDWF	_uart_tx_head, W, B
	MOVWF	r0x05
	CLRF	r0x06
	MOVLW	LOW(_uart_tx_buf)
	ADDWF	r0x05, F
	MOVLW	HIGH(_uart_tx_buf)
	ADDWFC	r0x06, F
	MOVF	r0x04, W
	ADDWF	r0x00, W
	MOVWF	r0x07
	CLRF	WREG
	ADDWFC	r0x01, W
	MOVWF	r0x08
	CLRF	WREG
	ADDWFC	r0x02, W
	MOVWF	r0x09
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	MOVF	r0x09, W
	CALL	__gptrget1
	MOVWF	r0x07
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, FSR0H
	MOVFF	r0x07, INDF0
;	.line	53; src/uart_pic18.c	uart_tx_head++;
	MOVFF	_uart_tx_head, r0x05
	INCF	r0x05, W
	BANKSEL	_uart_tx_head
	MOVWF	_uart_tx_head, B
;	.line	54; src/uart_pic18.c	PIE1bits.TXIE = 1;
	BSF	_PIE1bits, 4
;	.line	48; src/uart_pic18.c	for (i = 0; i < len; i++) {
	INCF	r0x04, F
	BRA	_00129_DS_
_00131_DS_:
;	.line	56; src/uart_pic18.c	}
	MOVFF	PREINC1, r0x09
	MOVFF	PREINC1, r0x08
	MOVFF	PREINC1, r0x07
	MOVFF	PREINC1, r0x06
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_uart_pic18__uart_getc	code
_uart_getc:
;	.line	35; src/uart_pic18.c	uint8_t uart_getc(uint8_t *b)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	BANKSEL	_uart_rx_head
;	.line	37; src/uart_pic18.c	if (uart_rx_head == uart_rx_tail) {
	MOVF	_uart_rx_head, W, B
	BANKSEL	_uart_rx_tail
	XORWF	_uart_rx_tail, W, B
	BNZ	_00111_DS_
;	.line	38; src/uart_pic18.c	return 0;
	CLRF	WREG
	BRA	_00112_DS_
_00111_DS_:
;	.line	40; src/uart_pic18.c	*b = uart_rx_buf[uart_rx_tail & (UART_RX_SIZE - 1u)];
	MOVLW	0x1f
	BANKSEL	_uart_rx_tail
	ANDWF	_uart_rx_tail, W, B
	MOVWF	r0x03
	CLRF	r0x04
	MOVLW	LOW(_uart_rx_buf)
	ADDWF	r0x03, F
	MOVLW	HIGH(_uart_rx_buf)
	ADDWFC	r0x04, F
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, FSR0H
	MOVFF	INDF0, r0x03
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput1
;	.line	41; src/uart_pic18.c	uart_rx_tail++;
	MOVFF	_uart_rx_tail, r0x00
	INCF	r0x00, W
	BANKSEL	_uart_rx_tail
	MOVWF	_uart_rx_tail, B
;	.line	42; src/uart_pic18.c	return 1;
	MOVLW	0x01
_00112_DS_:
;	.line	43; src/uart_pic18.c	}
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_uart_pic18__uart_init	code
_uart_init:
	BANKSEL	_uart_rx_tail
;	.line	20; src/uart_pic18.c	uart_rx_head = uart_rx_tail = 0;
	CLRF	_uart_rx_tail, B
	BANKSEL	_uart_rx_head
	CLRF	_uart_rx_head, B
	BANKSEL	_uart_tx_tail
;	.line	21; src/uart_pic18.c	uart_tx_head = uart_tx_tail = 0;
	CLRF	_uart_tx_tail, B
	BANKSEL	_uart_tx_head
	CLRF	_uart_tx_head, B
	BANKSEL	_uart_rx_overruns
;	.line	22; src/uart_pic18.c	uart_rx_overruns = 0;
	CLRF	_uart_rx_overruns, B
;	.line	23; src/uart_pic18.c	TRISCbits.TRISC7 = 1;
	BSF	_TRISCbits, 7
;	.line	24; src/uart_pic18.c	TRISCbits.TRISC6 = 0;
	BCF	_TRISCbits, 6
;	.line	25; src/uart_pic18.c	BAUDCON = 0x08; /* BRG16 */
	MOVLW	0x08
	MOVWF	_BAUDCON
;	.line	26; src/uart_pic18.c	SPBRGH = 0;
	CLRF	_SPBRGH
;	.line	27; src/uart_pic18.c	SPBRG = UART_SPBRG;
	MOVLW	0x67
	MOVWF	_SPBRG
;	.line	28; src/uart_pic18.c	TXSTA = 0x24;   /* TXEN | BRGH, asynchronous */
	MOVLW	0x24
	MOVWF	_TXSTA
;	.line	29; src/uart_pic18.c	RCSTA = 0x90;   /* SPEN | CREN */
	MOVLW	0x90
	MOVWF	_RCSTA
;	.line	30; src/uart_pic18.c	IPR1bits.RCIP = 0;
	BCF	_IPR1bits, 5
;	.line	31; src/uart_pic18.c	IPR1bits.TXIP = 0;
	BCF	_IPR1bits, 4
;	.line	32; src/uart_pic18.c	PIE1bits.RCIE = 1;
	BSF	_PIE1bits, 5
;	.line	33; src/uart_pic18.c	}
	RETURN	



; Statistics:
; code size:	  422 (0x01a6) bytes ( 0.32%)
;           	  211 (0x00d3) words
; udata size:	  102 (0x0066) bytes ( 5.69%)
; access size:	   10 (0x000a) bytes


	end
