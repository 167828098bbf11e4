;--------------------------------------------------------
; File Created by SDCC : free open source ANSI-C Compiler
; Version 4.2.0 #13081 (Linux)
;--------------------------------------------------------
; PIC16 port for the Microchip 16-bit core micros
;--------------------------------------------------------
	list	p=18f4550
	radix	dec
	CONFIG	PLLDIV=5
	CONFIG	CPUDIV=OSC1_PLL2
	CONFIG	USBDIV=2
	CONFIG	FOSC=HSPLL_HS
	CONFIG	FCMEN=OFF
	CONFIG	IESO=OFF
	CONFIG	PWRT=ON
	CONFIG	BOR=ON
	CONFIG	BORV=3
	CONFIG	VREGEN=ON
	CONFIG	WDT=ON
	CONFIG	WDTPS=32
	CONFIG	CCP2MX=ON
	CONFIG	PBADEN=OFF
	CONFIG	LPT1OSC=OFF
	CONFIG	MCLRE=ON
	CONFIG	STVREN=ON
	CONFIG	LVP=OFF
	CONFIG	ICPRT=OFF
	CONFIG	XINST=OFF
	CONFIG	DEBUG=OFF
	CONFIG	CP0=OFF
	CONFIG	CP1=OFF
	CONFIG	CP2=OFF
	CONFIG	CP3=OFF
	CONFIG	CPB=OFF
	CONFIG	CPD=OFF
	CONFIG	WRT0=OFF
	CONFIG	WRT1=OFF
	CONFIG	WRT2=OFF
	CONFIG	WRT3=OFF
	CONFIG	WRTB=OFF
	CONFIG	WRTC=OFF
	CONFIG	WRTD=OFF
	CONFIG	EBTR0=OFF
	CONFIG	EBTR1=OFF
	CONFIG	EBTR2=OFF
	CONFIG	EBTR3=OFF
	CONFIG	EBTRB=OFF


;--------------------------------------------------------
; public variables in this module
;--------------------------------------------------------
	global	_board_servo_power
	global	_board_set_pulses_us
	global	_board_read_encoders
	global	_board_reset_encoders
	global	_board_link_send
	global	_board_usb_configured
	global	_isr_high
	global	_isr_low
	global	_main

;--------------------------------------------------------
; extern variables in this module
;--------------------------------------------------------
	extern	__gptrput4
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
	extern	_app
	extern	_enc_left
	extern	_enc_right
	extern	_uart_rx_buf
	extern	_uart_rx_head
	extern	_uart_rx_tail
	extern	_uart_tx_buf
	extern	_uart_tx_head
	extern	_uart_tx_tail
	extern	_uart_rx_overruns
	extern	_uart_tmp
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
	extern	_app_init
	extern	_app_link_init
	extern	_app_link_rx
	extern	_app_link_tick
	extern	_app_tick
	extern	_servo_us_to_ticks
	extern	_servo_chan_init
	extern	_servo_chan_set
	extern	_enc_reset
	extern	_uart_init
	extern	_uart_getc
	extern	_uart_send
	extern	__mullong
	extern	__divuint
	extern	__mulint

;--------------------------------------------------------
;	Equates to used internal registers
;--------------------------------------------------------
STATUS	equ	0xfd8
PCLATH	equ	0xffa
PCLATU	equ	0xffb
WREG	equ	0xfe8
BSR	equ	0xfe0
TBLPTRL	equ	0xff6
TBLPTRH	equ	0xff7
FSR0L	equ	0xfe9
FSR0H	equ	0xfea
FSR1L	equ	0xfe1
FSR2L	equ	0xfd9
INDF0	equ	0xfef
POSTINC1	equ	0xfe6
POSTDEC1	equ	0xfe5
PREINC1	equ	0xfe4
PLUSW2	equ	0xfdb
PRODL	equ	0xff3
PRODH	equ	0xff4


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
r0x0a	res	1
r0x0b	res	1
r0x0c	res	1
r0x0d	res	1
r0x0e	res	1
r0x0f	res	1

udata_main_pic18_0	udata
_servo_l	res	9

udata_main_pic18_1	udata
_servo_r	res	9

udata_main_pic18_2	udata
_servo_frames	res	4

udata_main_pic18_3	udata
_servo_frame_seq	res	1

udata_main_pic18_4	udata
_ccp_next	res	2

udata_main_pic18_5	udata
_uart_link	res	45

udata_main_pic18_6	udata
_main_b_65536_136	res	1

;--------------------------------------------------------
; interrupt vector
;--------------------------------------------------------

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; ; Starting pCode block for absolute section
; ;-----------------------------------------
S_main_pic18_ivec_0x1_isr_high	code	0X000008
ivec_0x1_isr_high:
	GOTO	_isr_high

; ; Starting pCode block for absolute section
; ;-----------------------------------------
S_main_pic18_ivec_0x2_isr_low	code	0X000018
ivec_0x2_isr_low:
	GOTO	_isr_low

; I code from now on!
; ; Starting pCode block
S_main_pic18__main	code
_main:
;	.line	271; src/main_pic18.c	uint8_t led_div = 0;
	CLRF	r0x00
;	.line	275; src/main_pic18.c	cause = reset_cause();
	CALL	_reset_cause
	MOVWF	r0x01
;	.line	276; src/main_pic18.c	ports_init();
	CALL	_ports_init
;	.line	278; src/main_pic18.c	(FW_WITH_UART ? HMV_TRANSPORT_UART : 0u)));
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_app_init
	MOVF	POSTINC1, F
	MOVF	POSTINC1, F
;	.line	279; src/main_pic18.c	servo_timer_init();
	CALL	_servo_timer_init
;	.line	280; src/main_pic18.c	encoder_irq_init();
	CALL	_encoder_irq_init
;	.line	282; src/main_pic18.c	app_link_init(&uart_link, LINK_UART);
	MOVLW	HIGH(_uart_link)
	MOVWF	r0x02
	MOVLW	LOW(_uart_link)
	MOVWF	r0x01
	MOVLW	0x80
	MOVWF	r0x03
	MOVLW	0x00
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_app_link_init
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	283; src/main_pic18.c	uart_init();
	CALL	_uart_init
;	.line	289; src/main_pic18.c	RCONbits.IPEN = 1;
	BSF	_RCONbits, 7
;	.line	290; src/main_pic18.c	INTCONbits.GIEH = 1;
	BSF	_INTCONbits, 7
;	.line	291; src/main_pic18.c	INTCONbits.GIEL = 1;
	BSF	_INTCONbits, 6
;	.line	293; src/main_pic18.c	seen_seq = servo_frame_seq;
	MOVFF	_servo_frame_seq, r0x01
_00340_DS_:
	clrwdt
_00332_DS_:
;	.line	297; src/main_pic18.c	while (uart_getc(&b)) {
	MOVLW	HIGH(_main_b_65536_136)
	MOVWF	r0x03
	MOVLW	LOW(_main_b_65536_136)
	MOVWF	r0x02
	MOVLW	0x80
; #	MOVWF	r0x04
; #	MOVF	r0x04, W
	MOVWF	r0x04
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	CALL	_uart_getc
	MOVWF	r0x02
	MOVLW	0x03
	ADDWF	FSR1L, F
	MOVF	r0x02, W
	BZ	_00334_DS_
;	.line	298; src/main_pic18.c	app_link_rx(&uart_link, b);
	MOVLW	HIGH(_uart_link)
	MOVWF	r0x03
	MOVLW	LOW(_uart_link)
	MOVWF	r0x02
	MOVLW	0x80
	MOVWF	r0x04
	BANKSEL	_main_b_65536_136
	MOVF	_main_b_65536_136, W, B
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	CALL	_app_link_rx
	MOVLW	0x04
	ADDWF	FSR1L, F
	BRA	_00332_DS_
_00334_DS_:
;	.line	304; src/main_pic18.c	frames = (uint8_t)(servo_frame_seq - seen_seq);
	MOVF	r0x01, W
	BANKSEL	_servo_frame_seq
	SUBWF	_servo_frame_seq, W, B
	MOVWF	r0x02
;	.line	305; src/main_pic18.c	if (frames != 0u) {
	MOVF	r0x02, W
	BZ	_00340_DS_
;	.line	306; src/main_pic18.c	seen_seq = (uint8_t)(seen_seq + frames);
	MOVF	r0x02, W
	ADDWF	r0x01, F
;	.line	307; src/main_pic18.c	app_tick((uint16_t)frames * SERVO_FRAME_MS);
	MOVFF	r0x02, r0x03
	CLRF	r0x04
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVLW	0x00
	MOVWF	POSTDEC1
	MOVLW	0x14
	MOVWF	POSTDEC1
	CALL	__mulint
	MOVWF	r0x03
	MOVFF	PRODL, r0x04
	MOVLW	0x04
	ADDWF	FSR1L, F
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_app_tick
	MOVF	POSTINC1, F
	MOVF	POSTINC1, F
;	.line	309; src/main_pic18.c	app_link_tick(&uart_link, (uint16_t)frames * SERVO_FRAME_MS);
	MOVLW	HIGH(_uart_link)
	MOVWF	r0x06
	MOVLW	LOW(_uart_link)
	MOVWF	r0x05
	MOVLW	0x80
	MOVWF	r0x07
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	CALL	_app_link_tick
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	314; src/main_pic18.c	led_div = (uint8_t)(led_div + frames);
	MOVF	r0x02, W
	ADDWF	r0x00, F
;	.line	315; src/main_pic18.c	if (led_div >= 25u) {
	MOVLW	0x19
	SUBWF	r0x00, W
	BTFSS	STATUS, 0
	BRA	_00340_DS_
;	.line	316; src/main_pic18.c	led_div = 0;
	CLRF	r0x00
	btg	_LATD, 3, 0
	BRA	_00340_DS_
;	.line	321; src/main_pic18.c	}
	RETURN	

; ; Starting pCode block
S_main_pic18__encoder_irq_init	code
_encoder_irq_init:
;	.line	245; src/main_pic18.c	INTCON2bits.INTEDG1 = 1; /* rising edges */
	BSF	_INTCON2bits, 5
;	.line	246; src/main_pic18.c	INTCON2bits.INTEDG2 = 1;
	BSF	_INTCON2bits, 4
;	.line	247; src/main_pic18.c	INTCON3bits.INT1IP = 0;  /* low priority */
	BCF	_INTCON3bits, 6
;	.line	248; src/main_pic18.c	INTCON3bits.INT2IP = 0;
	BCF	_INTCON3bits, 7
;	.line	249; src/main_pic18.c	INTCON3bits.INT1IF = 0;
	BCF	_INTCON3bits, 0
;	.line	250; src/main_pic18.c	INTCON3bits.INT2IF = 0;
	BCF	_INTCON3bits, 1
;	.line	251; src/main_pic18.c	INTCON3bits.INT1IE = 1;
	BSF	_INTCON3bits, 3
;	.line	252; src/main_pic18.c	INTCON3bits.INT2IE = 1;
	BSF	_INTCON3bits, 4
;	.line	253; src/main_pic18.c	}
	RETURN	

; ; Starting pCode block
S_main_pic18__servo_timer_init	code
_servo_timer_init:
;	.line	219; src/main_pic18.c	static void servo_timer_init(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
;	.line	221; src/main_pic18.c	uint16_t w = servo_us_to_ticks(SERVO_NEUTRAL_US);
	MOVLW	0x05
	MOVWF	POSTDEC1
	MOVLW	0xdc
	MOVWF	POSTDEC1
	CALL	_servo_us_to_ticks
	MOVWF	r0x00
	MOVFF	PRODL, r0x01
	MOVF	POSTINC1, F
	MOVF	POSTINC1, F
;	.line	222; src/main_pic18.c	T1CON = 0xA0;  /* RD16, 1:4 prescaler, internal clock, off */
	MOVLW	0xa0
	MOVWF	_T1CON
;	.line	223; src/main_pic18.c	TMR1H = 0;
	CLRF	_TMR1H
;	.line	224; src/main_pic18.c	TMR1L = 0;
	CLRF	_TMR1L
;	.line	225; src/main_pic18.c	servo_chan_init(&servo_l, 3000u, w);
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	MOVLW	0x0b
	MOVWF	POSTDEC1
	MOVLW	0xb8
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_servo_l)
	MOVWF	POSTDEC1
	MOVLW	LOW(_servo_l)
	MOVWF	POSTDEC1
	CALL	_servo_chan_init
	MOVLW	0x07
	ADDWF	FSR1L, F
;	.line	226; src/main_pic18.c	servo_chan_init(&servo_r, (uint16_t)(3000u + SERVO_RIGHT_PHASE_TICKS), w);
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	0xe8
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_servo_r)
	MOVWF	POSTDEC1
	MOVLW	LOW(_servo_r)
	MOVWF	POSTDEC1
	CALL	_servo_chan_init
	MOVLW	0x07
	ADDWF	FSR1L, F
;	.line	227; src/main_pic18.c	T3CON = 0x00;  /* CCP1 and CCP2 both use Timer1 */
	CLRF	_T3CON
;	.line	228; src/main_pic18.c	CCPR1H = (uint8_t)(3000u >> 8);
	MOVLW	0x0b
	MOVWF	_CCPR1H
;	.line	229; src/main_pic18.c	CCPR1L = (uint8_t)(3000u & 0xFFu);
	MOVLW	0xb8
	MOVWF	_CCPR1L
;	.line	230; src/main_pic18.c	CCPR2H = (uint8_t)((3000u + SERVO_RIGHT_PHASE_TICKS) >> 8);
	MOVLW	0x80
	MOVWF	_CCPR2H
;	.line	231; src/main_pic18.c	CCPR2L = (uint8_t)((3000u + SERVO_RIGHT_PHASE_TICKS) & 0xFFu);
	MOVLW	0xe8
	MOVWF	_CCPR2L
; #	MOVLW	0x0a
; #	MOVWF	_CCP1CON
; #	MOVLW	0x0a
;	.line	232; src/main_pic18.c	CCP1CON = 0x0A; /* compare, software interrupt on match */
	MOVLW	0x0a
;	.line	233; src/main_pic18.c	CCP2CON = 0x0A;
	MOVWF	_CCP1CON
	MOVWF	_CCP2CON
;	.line	234; src/main_pic18.c	PIR1bits.CCP1IF = 0;
	BCF	_PIR1bits, 2
;	.line	235; src/main_pic18.c	PIR2bits.CCP2IF = 0;
	BCF	_PIR2bits, 0
;	.line	236; src/main_pic18.c	IPR1bits.CCP1IP = 1;
	BSF	_IPR1bits, 2
;	.line	237; src/main_pic18.c	IPR2bits.CCP2IP = 1;
	BSF	_IPR2bits, 0
;	.line	238; src/main_pic18.c	PIE1bits.CCP1IE = 1;
	BSF	_PIE1bits, 2
;	.line	239; src/main_pic18.c	PIE2bits.CCP2IE = 1;
	BSF	_PIE2bits, 0
;	.line	240; src/main_pic18.c	T1CONbits.TMR1ON = 1;
	BSF	_T1CONbits, 0
;	.line	241; src/main_pic18.c	}
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_main_pic18__ports_init	code
_ports_init:
;	.line	212; src/main_pic18.c	LATD = 0;
	CLRF	_LATD
;	.line	213; src/main_pic18.c	TRISD = 0xF0; /* RD0..RD3 outputs */
	MOVLW	0xf0
	MOVWF	_TRISD
;	.line	214; src/main_pic18.c	ADCON1 = 0x0F; /* all analog inputs off */
	MOVLW	0x0f
	MOVWF	_ADCON1
;	.line	215; src/main_pic18.c	CMCON = 0x07;  /* comparators off */
	MOVLW	0x07
	MOVWF	_CMCON
;	.line	216; src/main_pic18.c	TRISB |= 0x06; /* RB1, RB2 inputs */
	MOVLW	0x06
	IORWF	_TRISB, F
;	.line	217; src/main_pic18.c	}
	RETURN	

; ; Starting pCode block
S_main_pic18__reset_cause	code
_reset_cause:
;	.line	190; src/main_pic18.c	static uint8_t reset_cause(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
;	.line	193; src/main_pic18.c	if (!RCONbits.NOT_POR) {
	BTFSC	_RCONbits, 1
	BRA	_00292_DS_
;	.line	194; src/main_pic18.c	cause = HMV_RESET_POWER_ON;
	CLRF	r0x00
	BRA	_00293_DS_
_00292_DS_:
;	.line	195; src/main_pic18.c	} else if (!RCONbits.NOT_TO) {
	BTFSC	_RCONbits, 3
	BRA	_00289_DS_
;	.line	196; src/main_pic18.c	cause = HMV_RESET_WATCHDOG;
	MOVLW	0x01
	MOVWF	r0x00
	BRA	_00293_DS_
_00289_DS_:
;	.line	197; src/main_pic18.c	} else if (!RCONbits.NOT_BOR) {
	BTFSC	_RCONbits, 0
	BRA	_00286_DS_
;	.line	198; src/main_pic18.c	cause = HMV_RESET_BROWN_OUT;
	MOVLW	0x02
	MOVWF	r0x00
	BRA	_00293_DS_
_00286_DS_:
;	.line	199; src/main_pic18.c	} else if (!RCONbits.NOT_RI || (STKPTR & 0xC0u)) {
	BTFSS	_RCONbits, 4
	BRA	_00281_DS_
	MOVFF	_STKPTR, r0x01
	MOVF	r0x01, W
	ANDLW	0xc0
	BZ	_00282_DS_
_00281_DS_:
;	.line	200; src/main_pic18.c	cause = HMV_RESET_OTHER;
	MOVLW	0x04
	MOVWF	r0x00
	BRA	_00293_DS_
_00282_DS_:
;	.line	202; src/main_pic18.c	cause = HMV_RESET_MCLR;
	MOVLW	0x03
	MOVWF	r0x00
_00293_DS_:
;	.line	204; src/main_pic18.c	RCON |= 0x13u;    /* set NOT_POR, NOT_BOR, NOT_RI for the next reset */
	MOVLW	0x13
	IORWF	_RCON, F
;	.line	205; src/main_pic18.c	STKPTR &= 0x3Fu;  /* clear STKFUL / STKUNF */
	MOVLW	0x3f
	ANDWF	_STKPTR, F
;	.line	206; src/main_pic18.c	return cause;
	MOVF	r0x00, W
;	.line	207; src/main_pic18.c	}
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_main_pic18__board_usb_configured	code
_board_usb_configured:
;	.line	185; src/main_pic18.c	return 0;
	CLRF	WREG
;	.line	187; src/main_pic18.c	}
	RETURN	

; ; Starting pCode block
S_main_pic18__board_link_send	code
_board_link_send:
;	.line	165; src/main_pic18.c	void board_link_send(uint8_t link, const uint8_t *data, uint8_t len)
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
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
	MOVLW	0x06
	MOVFF	PLUSW2, r0x04
;	.line	174; src/main_pic18.c	if (link == LINK_UART) {
	MOVF	r0x00, W
	BNZ	_00271_DS_
;	.line	175; src/main_pic18.c	uart_send(data, len);
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_uart_send
	MOVLW	0x04
	ADDWF	FSR1L, F
_00271_DS_:
;	.line	178; src/main_pic18.c	}
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_main_pic18__board_reset_encoders	code
_board_reset_encoders:
;	.line	159; src/main_pic18.c	LOW_IRQ_OFF();
	BCF	_INTCONbits, 6
;	.line	160; src/main_pic18.c	enc_reset(&enc_left);
	MOVLW	0x80
; #	MOVWF	r0x02
; #	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_enc_left)
	MOVWF	POSTDEC1
	MOVLW	LOW(_enc_left)
	MOVWF	POSTDEC1
	CALL	_enc_reset
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	161; src/main_pic18.c	enc_reset(&enc_right);
	MOVLW	0x80
; #	MOVWF	r0x02
; #	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_enc_right)
	MOVWF	POSTDEC1
	MOVLW	LOW(_enc_right)
	MOVWF	POSTDEC1
	CALL	_enc_reset
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	162; src/main_pic18.c	LOW_IRQ_ON();
	BSF	_INTCONbits, 6
;	.line	163; src/main_pic18.c	}
	RETURN	

; ; Starting pCode block
S_main_pic18__board_read_encoders	code
_board_read_encoders:
;	.line	132; src/main_pic18.c	void board_read_encoders(hmv_encoders_t *out)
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
	MOVFF	r0x0a, POSTDEC1
	MOVFF	r0x0b, POSTDEC1
	MOVFF	r0x0c, POSTDEC1
	MOVFF	r0x0d, POSTDEC1
	MOVFF	r0x0e, POSTDEC1
	MOVFF	r0x0f, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
_00244_DS_:
;	.line	143; src/main_pic18.c	seq = servo_frame_seq;
	MOVFF	_servo_frame_seq, r0x03
;	.line	144; src/main_pic18.c	frames = servo_frames;
	MOVFF	_servo_frames, r0x04
	MOVFF	(_servo_frames + 1), r0x05
	MOVFF	(_servo_frames + 2), r0x06
	MOVFF	(_servo_frames + 3), r0x07
;	.line	145; src/main_pic18.c	rise = servo_l.rise;
	MOVFF	_servo_l, r0x08
	MOVFF	(_servo_l + 1), r0x09
;	.line	146; src/main_pic18.c	lo = TMR1L; /* RD16: reading TMR1L latches TMR1H */
	MOVFF	_TMR1L, r0x0a
;	.line	147; src/main_pic18.c	now = (uint16_t)(lo | ((uint16_t)TMR1H << 8));
	MOVFF	_TMR1H, r0x0b
	MOVF	r0x0b, W
	MOVWF	r0x0e
	CLRF	r0x0d
	CLRF	r0x0f
	MOVF	r0x0d, W
	IORWF	r0x0a, W
	MOVWF	r0x0a
	MOVF	r0x0e, W
	IORWF	r0x0f, W
	MOVWF	r0x0b
;	.line	148; src/main_pic18.c	} while (seq != servo_frame_seq);
	MOVF	r0x03, W
	BANKSEL	_servo_frame_seq
	XORWF	_servo_frame_seq, W, B
	BNZ	_00244_DS_
;	.line	149; src/main_pic18.c	out->timestamp_us = frames * (uint32_t)SERVO_FRAME_US + (uint16_t)(now - rise) / SERVO_TICKS_PER_US;
	MOVF	r0x00, W
	ADDLW	0x08
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x0d
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	CLRF	POSTDEC1
	CLRF	POSTDEC1
	MOVLW	0x4e
	MOVWF	POSTDEC1
	MOVLW	0x20
	MOVWF	POSTDEC1
	CALL	__mullong
	MOVWF	r0x04
	MOVFF	PRODL, r0x05
	MOVFF	PRODH, r0x06
	MOVFF	FSR0L, r0x07
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x08, W
	SUBWF	r0x0a, W
	MOVWF	r0x08
	MOVF	r0x09, W
	SUBWFB	r0x0b, W
	MOVWF	r0x09
	CLRF	POSTDEC1
	MOVLW	0x03
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	CALL	__divuint
	MOVWF	r0x08
	MOVFF	PRODL, r0x09
	MOVLW	0x04
	ADDWF	FSR1L, F
	CLRF	r0x0a
	CLRF	r0x0b
	MOVF	r0x08, W
	ADDWF	r0x04, F
	MOVF	r0x09, W
	ADDWFC	r0x05, F
	MOVF	r0x0a, W
	ADDWFC	r0x06, F
	MOVF	r0x0b, W
	ADDWFC	r0x07, F
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, PRODH
	MOVFF	r0x06, TBLPTRL
	MOVFF	r0x07, TBLPTRH
	MOVFF	r0x03, FSR0L
	MOVFF	r0x0c, PRODL
	MOVF	r0x0d, W
	CALL	__gptrput4
;	.line	151; src/main_pic18.c	LOW_IRQ_OFF();
	BCF	_INTCONbits, 6
;	.line	152; src/main_pic18.c	out->left = enc_left.count;
	MOVFF	_enc_left, r0x03
	MOVFF	(_enc_left + 1), r0x04
	MOVFF	(_enc_left + 2), r0x05
	MOVFF	(_enc_left + 3), r0x06
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, PRODH
	MOVFF	r0x05, TBLPTRL
	MOVFF	r0x06, TBLPTRH
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput4
;	.line	153; src/main_pic18.c	out->right = enc_right.count;
	MOVLW	0x04
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	_enc_right, r0x03
	MOVFF	(_enc_right + 1), r0x04
	MOVFF	(_enc_right + 2), r0x05
	MOVFF	(_enc_right + 3), r0x06
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, PRODH
	MOVFF	r0x05, TBLPTRL
	MOVFF	r0x06, TBLPTRH
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput4
;	.line	154; src/main_pic18.c	LOW_IRQ_ON();
	BSF	_INTCONbits, 6
;	.line	155; src/main_pic18.c	}
	MOVFF	PREINC1, r0x0f
	MOVFF	PREINC1, r0x0e
	MOVFF	PREINC1, r0x0d
	MOVFF	PREINC1, r0x0c
	MOVFF	PREINC1, r0x0b
	MOVFF	PREINC1, r0x0a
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
S_main_pic18__board_set_pulses_us	code
_board_set_pulses_us:
;	.line	126; src/main_pic18.c	void board_set_pulses_us(uint16_t left_us, uint16_t right_us)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	128; src/main_pic18.c	servo_chan_set(&servo_l, servo_us_to_ticks(left_us));
	MOVLW	HIGH(_servo_l)
	MOVWF	r0x05
	MOVLW	LOW(_servo_l)
	MOVWF	r0x04
	MOVLW	0x80
	MOVWF	r0x06
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_servo_us_to_ticks
	MOVWF	r0x00
	MOVFF	PRODL, r0x01
	MOVF	POSTINC1, F
	MOVF	POSTINC1, F
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	CALL	_servo_chan_set
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	129; src/main_pic18.c	servo_chan_set(&servo_r, servo_us_to_ticks(right_us));
	MOVLW	HIGH(_servo_r)
	MOVWF	r0x01
	MOVLW	LOW(_servo_r)
	MOVWF	r0x00
	MOVLW	0x80
	MOVWF	r0x04
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	CALL	_servo_us_to_ticks
	MOVWF	r0x02
	MOVFF	PRODL, r0x03
	MOVF	POSTINC1, F
	MOVF	POSTINC1, F
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_servo_chan_set
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	130; src/main_pic18.c	}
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
S_main_pic18__board_servo_power	code
_board_servo_power:
;	.line	119; src/main_pic18.c	void board_servo_power(uint8_t on)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
;	.line	121; src/main_pic18.c	servo_l.enabled = on;
	MOVF	r0x00, W
	BANKSEL	(_servo_l + 7)
	MOVWF	(_servo_l + 7), B
	BANKSEL	(_servo_r + 7)
;	.line	122; src/main_pic18.c	servo_r.enabled = on;
	MOVWF	(_servo_r + 7), B
;	.line	123; src/main_pic18.c	if (on) { PIN_SERVO_POWER = 1; } else { PIN_SERVO_POWER = 0; }
	MOVF	r0x00, W
	BZ	_00232_DS_
	BSF	_LATDbits, 2
	BRA	_00234_DS_
_00232_DS_:
	BCF	_LATDbits, 2
_00234_DS_:
;	.line	124; src/main_pic18.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_main_pic18__isr_low	code
_isr_low:
;	.line	100; src/main_pic18.c	void isr_low(void) __interrupt(2)
	MOVFF	STATUS, POSTDEC1
	MOVFF	BSR, POSTDEC1
	MOVWF	POSTDEC1
	MOVFF	PRODL, POSTDEC1
	MOVFF	PRODH, POSTDEC1
	MOVFF	FSR0L, POSTDEC1
	MOVFF	FSR0H, POSTDEC1
	MOVFF	PCLATH, POSTDEC1
	MOVFF	PCLATU, POSTDEC1
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
;	.line	102; src/main_pic18.c	if (INTCON3bits.INT1IF) {
	BTFSS	_INTCON3bits, 0
	BRA	_00151_DS_
;	.line	103; src/main_pic18.c	INTCON3bits.INT1IF = 0;
	BCF	_INTCON3bits, 0
;	.line	104; src/main_pic18.c	ENC_PULSE(enc_left);
	BSF	STATUS, 0
	BANKSEL	(_enc_left + 4)
	BTFSS	(_enc_left + 4), 7, B
	BCF	STATUS, 0
	BNC	_00145_DS_
	MOVFF	_enc_left, r0x00
	MOVFF	(_enc_left + 1), r0x01
	MOVFF	(_enc_left + 2), r0x02
	MOVFF	(_enc_left + 3), r0x03
	MOVLW	0xff
	ADDWF	r0x00, F
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	ADDWFC	r0x03, F
	MOVF	r0x00, W
; removed redundant BANKSEL
	MOVWF	_enc_left, B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_enc_left + 1), B
	MOVF	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_enc_left + 2), B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_enc_left + 3), B
	BRA	_00151_DS_
_00145_DS_:
	MOVFF	_enc_left, r0x00
	MOVFF	(_enc_left + 1), r0x01
	MOVFF	(_enc_left + 2), r0x02
	MOVFF	(_enc_left + 3), r0x03
	INCF	r0x00, F
	BNC	_00221_DS_
	INCF	r0x01, F
	BNC	_00221_DS_
	INFSNZ	r0x02, F
	INCF	r0x03, F
_00221_DS_:
	MOVF	r0x00, W
	BANKSEL	_enc_left
	MOVWF	_enc_left, B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_enc_left + 1), B
	MOVF	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_enc_left + 2), B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_enc_left + 3), B
_00151_DS_:
;	.line	106; src/main_pic18.c	if (INTCON3bits.INT2IF) {
	BTFSS	_INTCON3bits, 1
	BRA	_00159_DS_
;	.line	107; src/main_pic18.c	INTCON3bits.INT2IF = 0;
	BCF	_INTCON3bits, 1
;	.line	108; src/main_pic18.c	ENC_PULSE(enc_right);
	BSF	STATUS, 0
	BANKSEL	(_enc_right + 4)
	BTFSS	(_enc_right + 4), 7, B
	BCF	STATUS, 0
	BNC	_00153_DS_
	MOVFF	_enc_right, r0x00
	MOVFF	(_enc_right + 1), r0x01
	MOVFF	(_enc_right + 2), r0x02
	MOVFF	(_enc_right + 3), r0x03
	MOVLW	0xff
	ADDWF	r0x00, F
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	ADDWFC	r0x03, F
	MOVF	r0x00, W
; removed redundant BANKSEL
	MOVWF	_enc_right, B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_enc_right + 1), B
	MOVF	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_enc_right + 2), B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_enc_right + 3), B
	BRA	_00159_DS_
_00153_DS_:
	MOVFF	_enc_right, r0x00
	MOVFF	(_enc_right + 1), r0x01
	MOVFF	(_enc_right + 2), r0x02
	MOVFF	(_enc_right + 3), r0x03
	INCF	r0x00, F
	BNC	_00222_DS_
	INCF	r0x01, F
	BNC	_00222_DS_
	INFSNZ	r0x02, F
	INCF	r0x03, F
_00222_DS_:
	MOVF	r0x00, W
	BANKSEL	_enc_right
	MOVWF	_enc_right, B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_enc_right + 1), B
	MOVF	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_enc_right + 2), B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_enc_right + 3), B
_00159_DS_:
;	.line	110; src/main_pic18.c	if (PIR1bits.RCIF) {
	BTFSS	_PIR1bits, 5
	BRA	_00169_DS_
;	.line	111; src/main_pic18.c	UART_RX_ISR();
	BTFSS	_RCSTAbits, 1
	BRA	_00161_DS_
	BCF	_RCSTAbits, 4
	BSF	_RCSTAbits, 4
	MOVFF	_uart_rx_overruns, r0x00
	INCF	r0x00, W
	BANKSEL	_uart_rx_overruns
	MOVWF	_uart_rx_overruns, B
_00161_DS_:
	BANKSEL	_uart_rx_tail
	MOVF	_uart_rx_tail, W, B
	BANKSEL	_uart_rx_head
	SUBWF	_uart_rx_head, W, B
	MOVWF	r0x00
	MOVLW	0x20
	SUBWF	r0x00, W
	BC	_00163_DS_
	MOVLW	0x1f
; removed redundant BANKSEL
	ANDWF	_uart_rx_head, W, B
	MOVWF	r0x00
	CLRF	r0x01
	MOVLW	LOW(_uart_rx_buf)
	ADDWF	r0x00, F
	MOVLW	HIGH(_uart_rx_buf)
	ADDWFC	r0x01, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, FSR0H
	MOVFF	_RCREG, INDF0
	MOVFF	_uart_rx_head, r0x00
	INCF	r0x00, W
; removed redundant BANKSEL
	MOVWF	_uart_rx_head, B
	BRA	_00169_DS_
_00163_DS_:
	MOVFF	_RCREG, _uart_tmp
	MOVFF	_uart_rx_overruns, r0x00
	INCF	r0x00, W
	BANKSEL	_uart_rx_overruns
	MOVWF	_uart_rx_overruns, B
_00169_DS_:
;	.line	113; src/main_pic18.c	if (PIE1bits.TXIE && PIR1bits.TXIF) {
	BTFSS	_PIE1bits, 4
	BRA	_00179_DS_
	BTFSS	_PIR1bits, 4
	BRA	_00179_DS_
	BANKSEL	_uart_tx_head
;	.line	114; src/main_pic18.c	UART_TX_ISR();
	MOVF	_uart_tx_head, W, B
	BANKSEL	_uart_tx_tail
	XORWF	_uart_tx_tail, W, B
	BZ	_00171_DS_
	MOVLW	0x3f
	BANKSEL	_uart_tx_tail
	ANDWF	_uart_tx_tail, W, B
	MOVWF	r0x00
	CLRF	r0x01
	MOVLW	LOW(_uart_tx_buf)
	ADDWF	r0x00, F
	MOVLW	HIGH(_uart_tx_buf)
	ADDWFC	r0x01, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, FSR0H
	MOVFF	INDF0, _TXREG
	MOVFF	_uart_tx_tail, r0x00
	INCF	r0x00, W
; removed redundant BANKSEL
	MOVWF	_uart_tx_tail, B
	BRA	_00179_DS_
_00171_DS_:
	BCF	_PIE1bits, 4
_00179_DS_:
;	.line	116; src/main_pic18.c	}
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, PCLATU
	MOVFF	PREINC1, PCLATH
	MOVFF	PREINC1, FSR0H
	MOVFF	PREINC1, FSR0L
	MOVFF	PREINC1, PRODH
	MOVFF	PREINC1, PRODL
	MOVF	PREINC1, W
	MOVFF	PREINC1, BSR
	MOVFF	PREINC1, STATUS
	RETFIE	

; ; Starting pCode block
S_main_pic18__isr_high	code
_isr_high:
;	.line	78; src/main_pic18.c	void isr_high(void) __interrupt(1)
	MOVFF	STATUS, POSTDEC1
	MOVFF	BSR, POSTDEC1
	MOVWF	POSTDEC1
	MOVFF	PRODL, POSTDEC1
	MOVFF	PRODH, POSTDEC1
	MOVFF	FSR0L, POSTDEC1
	MOVFF	FSR0H, POSTDEC1
	MOVFF	PCLATH, POSTDEC1
	MOVFF	PCLATU, POSTDEC1
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
;	.line	80; src/main_pic18.c	if (PIR1bits.CCP1IF) {
	BTFSS	_PIR1bits, 2
	BRA	_00122_DS_
	BANKSEL	(_servo_l + 8)
;	.line	81; src/main_pic18.c	if (SERVO_NEXT_LEVEL(servo_l)) { PIN_SERVO_LEFT = 1; } else { PIN_SERVO_LEFT = 0; }
	MOVF	(_servo_l + 8), W, B
	BNZ	_00106_DS_
; removed redundant BANKSEL
	MOVF	(_servo_l + 7), W, B
	BZ	_00106_DS_
	BSF	_LATDbits, 0
	BRA	_00107_DS_
_00106_DS_:
	BCF	_LATDbits, 0
_00107_DS_:
;	.line	82; src/main_pic18.c	PIR1bits.CCP1IF = 0;
	BCF	_PIR1bits, 2
	BANKSEL	(_servo_l + 8)
;	.line	83; src/main_pic18.c	if (!servo_l.high) {
	MOVF	(_servo_l + 8), W, B
	BNZ	_00118_DS_
;	.line	84; src/main_pic18.c	servo_frames++;
	MOVFF	_servo_frames, r0x00
	MOVFF	(_servo_frames + 1), r0x01
	MOVFF	(_servo_frames + 2), r0x02
	MOVFF	(_servo_frames + 3), r0x03
	MOVF	r0x00, W
	ADDLW	0x01
	BANKSEL	_servo_frames
	MOVWF	_servo_frames, B
	MOVLW	0x00
	ADDWFC	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_servo_frames + 1), B
	MOVLW	0x00
	ADDWFC	r0x02, W
; removed redundant BANKSEL
	MOVWF	(_servo_frames + 2), B
	MOVLW	0x00
	ADDWFC	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_servo_frames + 3), B
;	.line	85; src/main_pic18.c	servo_frame_seq++;
	MOVFF	_servo_frame_seq, r0x00
	INCF	r0x00, W
	BANKSEL	_servo_frame_seq
	MOVWF	_servo_frame_seq, B
_00118_DS_:
	BANKSEL	(_servo_l + 8)
;	.line	87; src/main_pic18.c	SERVO_EVENT(servo_l, (uint16_t)(CCPR1L | ((uint16_t)CCPR1H << 8)), ccp_next);
	MOVF	(_servo_l + 8), W, B
	BZ	_00116_DS_
; removed redundant BANKSEL
	CLRF	(_servo_l + 8), B
; removed redundant BANKSEL
	MOVF	_servo_l, W, B
	MOVWF	r0x00
; removed redundant BANKSEL
	MOVF	(_servo_l + 1), W, B
	MOVWF	r0x01
	MOVLW	0x60
	ADDWF	r0x00, F
	MOVLW	0xea
	ADDWFC	r0x01, F
	MOVF	r0x00, W
	BANKSEL	_ccp_next
	MOVWF	_ccp_next, B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_ccp_next + 1), B
	BRA	_00119_DS_
_00116_DS_:
	MOVFF	_CCPR1H, r0x00
	CLRF	r0x01
	MOVF	r0x00, W
	MOVWF	r0x03
	CLRF	r0x02
	MOVFF	_CCPR1L, r0x00
	MOVF	r0x00, W
	IORWF	r0x02, F
	MOVF	r0x01, W
	IORWF	r0x03, F
	MOVF	r0x02, W
	BANKSEL	_servo_l
	MOVWF	_servo_l, B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_servo_l + 1), B
; removed redundant BANKSEL
	MOVF	(_servo_l + 6), W, B
	BNZ	_00111_DS_
	MOVFF	(_servo_l + 4), r0x00
	MOVFF	(_servo_l + 5), r0x01
	MOVF	r0x00, W
; removed redundant BANKSEL
	MOVWF	(_servo_l + 2), B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_servo_l + 3), B
_00111_DS_:
	BANKSEL	(_servo_l + 7)
	MOVF	(_servo_l + 7), W, B
	BZ	_00113_DS_
	MOVLW	0x01
; removed redundant BANKSEL
	MOVWF	(_servo_l + 8), B
	MOVFF	_CCPR1H, r0x00
	CLRF	r0x01
	MOVF	r0x00, W
	MOVWF	r0x03
	CLRF	r0x02
	MOVFF	_CCPR1L, r0x00
	MOVF	r0x00, W
	IORWF	r0x02, F
	MOVF	r0x01, W
	IORWF	r0x03, F
; removed redundant BANKSEL
	MOVF	(_servo_l + 2), W, B
	ADDWF	r0x02, W
	BANKSEL	_ccp_next
	MOVWF	_ccp_next, B
	BANKSEL	(_servo_l + 3)
	MOVF	(_servo_l + 3), W, B
	ADDWFC	r0x03, W
	BANKSEL	(_ccp_next + 1)
	MOVWF	(_ccp_next + 1), B
	BRA	_00119_DS_
_00113_DS_:
	MOVFF	_CCPR1H, r0x00
	CLRF	r0x01
	MOVF	r0x00, W
	MOVWF	r0x03
	CLRF	r0x02
	MOVFF	_CCPR1L, r0x00
	MOVF	r0x00, W
	IORWF	r0x02, F
	MOVF	r0x01, W
	IORWF	r0x03, F
	MOVLW	0x60
	ADDWF	r0x02, F
	MOVLW	0xea
	ADDWFC	r0x03, F
	MOVF	r0x02, W
	BANKSEL	_ccp_next
	MOVWF	_ccp_next, B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_ccp_next + 1), B
_00119_DS_:
	BANKSEL	(_ccp_next + 1)
;	.line	88; src/main_pic18.c	CCPR1H = (uint8_t)(ccp_next >> 8);
	MOVF	(_ccp_next + 1), W, B
	MOVWF	_CCPR1H
; removed redundant BANKSEL
;	.line	89; src/main_pic18.c	CCPR1L = (uint8_t)ccp_next;
	MOVF	_ccp_next, W, B
	MOVWF	_CCPR1L
_00122_DS_:
;	.line	91; src/main_pic18.c	if (PIR2bits.CCP2IF) {
	BTFSS	_PIR2bits, 0
	BRA	_00139_DS_
	BANKSEL	(_servo_r + 8)
;	.line	92; src/main_pic18.c	if (SERVO_NEXT_LEVEL(servo_r)) { PIN_SERVO_RIGHT = 1; } else { PIN_SERVO_RIGHT = 0; }
	MOVF	(_servo_r + 8), W, B
	BNZ	_00124_DS_
; removed redundant BANKSEL
	MOVF	(_servo_r + 7), W, B
	BZ	_00124_DS_
	BSF	_LATDbits, 1
	BRA	_00125_DS_
_00124_DS_:
	BCF	_LATDbits, 1
_00125_DS_:
;	.line	93; src/main_pic18.c	PIR2bits.CCP2IF = 0;
	BCF	_PIR2bits, 0
	BANKSEL	(_servo_r + 8)
;	.line	94; src/main_pic18.c	SERVO_EVENT(servo_r, (uint16_t)(CCPR2L | ((uint16_t)CCPR2H << 8)), ccp_next);
	MOVF	(_servo_r + 8), W, B
	BZ	_00132_DS_
; removed redundant BANKSEL
	CLRF	(_servo_r + 8), B
; removed redundant BANKSEL
	MOVF	_servo_r, W, B
	MOVWF	r0x00
; removed redundant BANKSEL
	MOVF	(_servo_r + 1), W, B
	MOVWF	r0x01
	MOVLW	0x60
	ADDWF	r0x00, F
	MOVLW	0xea
	ADDWFC	r0x01, F
	MOVF	r0x00, W
	BANKSEL	_ccp_next
	MOVWF	_ccp_next, B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_ccp_next + 1), B
	BRA	_00135_DS_
_00132_DS_:
	MOVFF	_CCPR2H, r0x00
	CLRF	r0x01
	MOVF	r0x00, W
	MOVWF	r0x03
	CLRF	r0x02
	MOVFF	_CCPR2L, r0x00
	MOVF	r0x00, W
	IORWF	r0x02, F
	MOVF	r0x01, W
	IORWF	r0x03, F
	MOVF	r0x02, W
	BANKSEL	_servo_r
	MOVWF	_servo_r, B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_servo_r + 1), B
; removed redundant BANKSEL
	MOVF	(_servo_r + 6), W, B
	BNZ	_00127_DS_
	MOVFF	(_servo_r + 4), r0x00
	MOVFF	(_servo_r + 5), r0x01
	MOVF	r0x00, W
; removed redundant BANKSEL
	MOVWF	(_servo_r + 2), B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_servo_r + 3), B
_00127_DS_:
	BANKSEL	(_servo_r + 7)
	MOVF	(_servo_r + 7), W, B
	BZ	_00129_DS_
	MOVLW	0x01
; removed redundant BANKSEL
	MOVWF	(_servo_r + 8), B
	MOVFF	_CCPR2H, r0x00
	CLRF	r0x01
	MOVF	r0x00, W
	MOVWF	r0x03
	CLRF	r0x02
	MOVFF	_CCPR2L, r0x00
	MOVF	r0x00, W
	IORWF	r0x02, F
	MOVF	r0x01, W
	IORWF	r0x03, F
; removed redundant BANKSEL
	MOVF	(_servo_r + 2), W, B
	ADDWF	r0x02, W
	BANKSEL	_ccp_next
	MOVWF	_ccp_next, B
	BANKSEL	(_servo_r + 3)
	MOVF	(_servo_r + 3), W, B
	ADDWFC	r0x03, W
	BANKSEL	(_ccp_next + 1)
	MOVWF	(_ccp_next + 1), B
	BRA	_00135_DS_
_00129_DS_:
	MOVFF	_CCPR2H, r0x00
	CLRF	r0x01
	MOVF	r0x00, W
	MOVWF	r0x03
	CLRF	r0x02
	MOVFF	_CCPR2L, r0x00
	MOVF	r0x00, W
	IORWF	r0x02, F
	MOVF	r0x01, W
	IORWF	r0x03, F
	MOVLW	0x60
	ADDWF	r0x02, F
	MOVLW	0xea
	ADDWFC	r0x03, F
	MOVF	r0x02, W
	BANKSEL	_ccp_next
	MOVWF	_ccp_next, B
	MOVF	r0x03, W
; removed redundant BANKSEL
	MOVWF	(_ccp_next + 1), B
_00135_DS_:
	BANKSEL	(_ccp_next + 1)
;	.line	95; src/main_pic18.c	CCPR2H = (uint8_t)(ccp_next >> 8);
	MOVF	(_ccp_next + 1), W, B
	MOVWF	_CCPR2H
; removed redundant BANKSEL
;	.line	96; src/main_pic18.c	CCPR2L = (uint8_t)ccp_next;
	MOVF	_ccp_next, W, B
	MOVWF	_CCPR2L
_00139_DS_:
;	.line	98; src/main_pic18.c	}
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, PCLATU
	MOVFF	PREINC1, PCLATH
	MOVFF	PREINC1, FSR0H
	MOVFF	PREINC1, FSR0L
	MOVFF	PREINC1, PRODH
	MOVFF	PREINC1, PRODL
	MOVF	PREINC1, W
	MOVFF	PREINC1, BSR
	MOVFF	PREINC1, STATUS
	RETFIE	



; Statistics:
; code size:	 2548 (0x09f4) bytes ( 1.94%)
;           	 1274 (0x04fa) words
; udata size:	   71 (0x0047) bytes ( 3.96%)
; access size:	   16 (0x0010) bytes


	end
