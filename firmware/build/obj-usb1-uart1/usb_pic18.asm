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
	global	_usbhw_ep0_send
	global	_usbhw_ep0_stall
	global	_usbhw_set_address
	global	_usbhw_configure
	global	_usbhw_ep_halted
	global	_usbhw_ep_set_halt
	global	_usb_configured
	global	_usb_cdc_send
	global	_usb_init
	global	_usb_poll
	global	_usb_bdt
	global	_ep0_out_buf
	global	_ep0_in_buf
	global	_ep2_out_buf
	global	_ep2_in_buf

;--------------------------------------------------------
; extern variables in this module
;--------------------------------------------------------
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
	extern	_app
	extern	_usbc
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
	extern	_app_stop
	extern	_usbc_reset
	extern	_usbc_setup
	extern	_usbc_in_done
	extern	_usbc_out
	extern	_usb_cdc_rx_byte
	extern	_usb_device_desc
	extern	_usb_config_desc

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
POSTINC1	equ	0xfe6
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

udata_usb_pic18_0	udata
_tx_head	res	1

udata_usb_pic18_1	udata
_tx_tail	res	1

udata_usb_pic18_2	udata
_ep2_in_toggle	res	1

udata_usb_pic18_3	udata
_ep2_out_toggle	res	1

udata_usb_pic18_4	udata
_halted	res	1

udata_usb_pic18_5	udata
_suspended	res	1

udata_usb_pic18_6	udata
_tx_buf	res	128

udata_usb_pic18_7	udata
_setup_pkt	res	8


ustat_usb_pic18_00	udata	0X0400
_usb_bdt       	res	24


ustat_usb_pic18_01	udata	0X0420
_ep0_out_buf   	res	8
_ep0_in_buf    	res	8


ustat_usb_pic18_02	udata	0X0440
_ep2_out_buf   	res	64
_ep2_in_buf    	res	64

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; I code from now on!
; ; Starting pCode block
S_usb_pic18__usb_poll	code
_usb_poll:
;	.line	277; src/usb_pic18.c	void usb_poll(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
;	.line	280; src/usb_pic18.c	if (UIRbits.ACTVIF) {
	BTFSS	_UIRbits, 2
	BRA	_00458_DS_
	BANKSEL	_suspended
;	.line	281; src/usb_pic18.c	if (suspended) {
	MOVF	_suspended, W, B
	BZ	_00488_DS_
;	.line	282; src/usb_pic18.c	UCONbits.SUSPND = 0;
	BCF	_UCONbits, 1
; removed redundant BANKSEL
;	.line	283; src/usb_pic18.c	suspended = 0;
	CLRF	_suspended, B
_00488_DS_:
;	.line	285; src/usb_pic18.c	for (guard = 0; UIRbits.ACTVIF && guard < 8u; guard++) {
	CLRF	r0x00
_00476_DS_:
	BTFSS	_UIRbits, 2
	BRA	_00458_DS_
	MOVLW	0x08
	SUBWF	r0x00, W
	BC	_00458_DS_
;	.line	286; src/usb_pic18.c	UIRbits.ACTVIF = 0;
	BCF	_UIRbits, 2
;	.line	285; src/usb_pic18.c	for (guard = 0; UIRbits.ACTVIF && guard < 8u; guard++) {
	INCF	r0x00, F
	BRA	_00476_DS_
_00458_DS_:
	BANKSEL	_suspended
;	.line	289; src/usb_pic18.c	if (suspended) {
	MOVF	_suspended, W, B
;	.line	290; src/usb_pic18.c	return;
	BNZ	_00482_DS_
;	.line	292; src/usb_pic18.c	if (UIRbits.URSTIF) {
	BTFSS	_UIRbits, 0
	BRA	_00462_DS_
;	.line	293; src/usb_pic18.c	bus_reset();
	CALL	_bus_reset
;	.line	294; src/usb_pic18.c	UIRbits.URSTIF = 0;
	BCF	_UIRbits, 0
_00462_DS_:
;	.line	296; src/usb_pic18.c	if (UIRbits.IDLEIF) {
	BTFSS	_UIRbits, 4
	BRA	_00466_DS_
;	.line	298; src/usb_pic18.c	if (usb_configured()) {
	CALL	_usb_configured
	MOVWF	r0x00
	MOVF	r0x00, W
	BZ	_00464_DS_
;	.line	299; src/usb_pic18.c	app_stop(HMV_STATUS_ERROR_STOP);
	MOVLW	0x04
	MOVWF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
_00464_DS_:
;	.line	301; src/usb_pic18.c	UIRbits.IDLEIF = 0;
	BCF	_UIRbits, 4
;	.line	302; src/usb_pic18.c	UCONbits.SUSPND = 1;
	BSF	_UCONbits, 1
;	.line	303; src/usb_pic18.c	suspended = 1;
	MOVLW	0x01
	BANKSEL	_suspended
	MOVWF	_suspended, B
;	.line	304; src/usb_pic18.c	return;
	BRA	_00482_DS_
_00466_DS_:
;	.line	306; src/usb_pic18.c	if (UIRbits.STALLIF) {
	BTFSS	_UIRbits, 5
	BRA	_00468_DS_
;	.line	307; src/usb_pic18.c	UEP0bits.EPSTALL = 0;
	BCF	_UEP0bits, 0
;	.line	308; src/usb_pic18.c	UIRbits.STALLIF = 0;
	BCF	_UIRbits, 5
_00468_DS_:
;	.line	310; src/usb_pic18.c	if (UIRbits.UERRIF) {
	BTFSS	_UIRbits, 1
	BRA	_00470_DS_
;	.line	311; src/usb_pic18.c	UEIR = 0;
	CLRF	_UEIR
;	.line	312; src/usb_pic18.c	UIRbits.UERRIF = 0;
	BCF	_UIRbits, 1
_00470_DS_:
;	.line	314; src/usb_pic18.c	if (UIRbits.SOFIF) {
	BTFSS	_UIRbits, 6
	BRA	_00498_DS_
;	.line	315; src/usb_pic18.c	UIRbits.SOFIF = 0;
	BCF	_UIRbits, 6
_00498_DS_:
;	.line	317; src/usb_pic18.c	for (guard = 0; UIRbits.TRNIF && guard < 4u; guard++) {
	CLRF	r0x00
_00480_DS_:
	BTFSS	_UIRbits, 3
	BRA	_00473_DS_
	MOVLW	0x04
	SUBWF	r0x00, W
	BC	_00473_DS_
;	.line	318; src/usb_pic18.c	uint8_t st = USTAT;
	MOVFF	_USTAT, r0x01
;	.line	319; src/usb_pic18.c	UIRbits.TRNIF = 0;
	BCF	_UIRbits, 3
;	.line	320; src/usb_pic18.c	transaction(st);
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	CALL	_transaction
	MOVF	POSTINC1, F
;	.line	317; src/usb_pic18.c	for (guard = 0; UIRbits.TRNIF && guard < 4u; guard++) {
	INCF	r0x00, F
	BRA	_00480_DS_
_00473_DS_:
;	.line	322; src/usb_pic18.c	pump_tx();
	CALL	_pump_tx
_00482_DS_:
;	.line	323; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_pic18__usb_init	code
_usb_init:
;	.line	268; src/usb_pic18.c	UCON = 0;
	CLRF	_UCON
;	.line	269; src/usb_pic18.c	UIE = 0;
	CLRF	_UIE
;	.line	270; src/usb_pic18.c	UEIE = 0;
	CLRF	_UEIE
;	.line	271; src/usb_pic18.c	UCFG = 0x14; /* on-chip pull-up, full speed, no ping-pong */
	MOVLW	0x14
	MOVWF	_UCFG
	BANKSEL	_suspended
;	.line	272; src/usb_pic18.c	suspended = 0;
	CLRF	_suspended, B
;	.line	273; src/usb_pic18.c	usbc_reset();
	CALL	_usbc_reset
;	.line	274; src/usb_pic18.c	UCON = 0x08; /* USBEN: attach */
	MOVLW	0x08
	MOVWF	_UCON
;	.line	275; src/usb_pic18.c	}
	RETURN	

; ; Starting pCode block
S_usb_pic18__transaction	code
_transaction:
;	.line	225; src/usb_pic18.c	static void transaction(uint8_t ustat)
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
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
;	.line	227; src/usb_pic18.c	uint8_t ep = (uint8_t)((ustat >> 3) & 0x0Fu);
	SWAPF	r0x00, W
	RLNCF	WREG, W
	ANDLW	0x1f
	MOVWF	r0x01
	MOVLW	0x0f
	ANDWF	r0x01, F
;	.line	228; src/usb_pic18.c	uint8_t in = (uint8_t)(ustat & 0x04u);
	MOVLW	0x04
	ANDWF	r0x00, F
;	.line	232; src/usb_pic18.c	if (ep == 0u) {
	MOVF	r0x01, W
	BTFSS	STATUS, 2
	BRA	_00355_DS_
;	.line	233; src/usb_pic18.c	if (in) {
	MOVF	r0x00, W
	BZ	_00348_DS_
;	.line	234; src/usb_pic18.c	usbc_in_done();
	CALL	_usbc_in_done
;	.line	235; src/usb_pic18.c	return;
	BRA	_00369_DS_
_00348_DS_:
;	.line	237; src/usb_pic18.c	n = BD_EP0_OUT.cnt;
	MOVFF	(_usb_bdt + 1), r0x02
	BANKSEL	_usb_bdt
;	.line	238; src/usb_pic18.c	if (BD_PID(BD_EP0_OUT.stat) == PID_SETUP) {
	RRNCF	_usb_bdt, W, B
	RRNCF	WREG, W
	ANDLW	0x3f
	MOVWF	r0x03
	CLRF	r0x04
	MOVLW	0x0f
	ANDWF	r0x03, F
	MOVF	r0x03, W
	XORLW	0x0d
	BNZ	_00437_DS_
	MOVF	r0x04, W
	BZ	_00438_DS_
_00437_DS_:
	BRA	_00378_DS_
_00438_DS_:
;	.line	239; src/usb_pic18.c	for (i = 0; i < 8u; i++) {
	CLRF	r0x03
_00360_DS_:
;	.line	240; src/usb_pic18.c	setup_pkt[i] = ep0_out_buf[i];
	MOVLW	LOW(_setup_pkt)
	ADDWF	r0x03, W
	MOVWF	r0x04
	CLRF	r0x05
	MOVLW	HIGH(_setup_pkt)
	ADDWFC	r0x05, F
	MOVLW	LOW(_ep0_out_buf)
	ADDWF	r0x03, W
	MOVWF	r0x06
	CLRF	r0x07
	MOVLW	HIGH(_ep0_out_buf)
	ADDWFC	r0x07, F
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, FSR0H
	MOVFF	INDF0, r0x06
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, FSR0H
	MOVFF	r0x06, INDF0
;	.line	239; src/usb_pic18.c	for (i = 0; i < 8u; i++) {
	INCF	r0x03, F
	MOVLW	0x08
	SUBWF	r0x03, W
	BNC	_00360_DS_
	BANKSEL	(_usb_bdt + 4)
;	.line	242; src/usb_pic18.c	BD_EP0_IN.stat = 0; /* abandon anything still queued on IN */
	CLRF	(_usb_bdt + 4), B
;	.line	243; src/usb_pic18.c	arm_ep0_out();
	CALL	_arm_ep0_out
;	.line	244; src/usb_pic18.c	usbc_setup(setup_pkt);
	MOVLW	0x80
; #	MOVWF	r0x05
; #	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_setup_pkt)
	MOVWF	POSTDEC1
	MOVLW	LOW(_setup_pkt)
	MOVWF	POSTDEC1
	CALL	_usbc_setup
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	245; src/usb_pic18.c	UCONbits.PKTDIS = 0; /* the SIE holds packets after a SETUP */
	BCF	_UCONbits, 4
	BRA	_00353_DS_
_00378_DS_:
;	.line	247; src/usb_pic18.c	for (i = 0; i < n && i < 8u; i++) {
	CLRF	r0x03
_00364_DS_:
	MOVF	r0x02, W
	SUBWF	r0x03, W
	BC	_00350_DS_
	MOVLW	0x08
	SUBWF	r0x03, W
	BC	_00350_DS_
;	.line	248; src/usb_pic18.c	setup_pkt[i] = ep0_out_buf[i];
	MOVLW	LOW(_setup_pkt)
	ADDWF	r0x03, W
	MOVWF	r0x04
	CLRF	r0x05
	MOVLW	HIGH(_setup_pkt)
	ADDWFC	r0x05, F
	MOVLW	LOW(_ep0_out_buf)
	ADDWF	r0x03, W
	MOVWF	r0x06
	CLRF	r0x07
	MOVLW	HIGH(_ep0_out_buf)
	ADDWFC	r0x07, F
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, FSR0H
	MOVFF	INDF0, r0x06
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, FSR0H
	MOVFF	r0x06, INDF0
;	.line	247; src/usb_pic18.c	for (i = 0; i < n && i < 8u; i++) {
	INCF	r0x03, F
	BRA	_00364_DS_
_00350_DS_:
;	.line	250; src/usb_pic18.c	arm_ep0_out();
	CALL	_arm_ep0_out
;	.line	251; src/usb_pic18.c	usbc_out(setup_pkt, n);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_setup_pkt)
	MOVWF	POSTDEC1
	MOVLW	LOW(_setup_pkt)
	MOVWF	POSTDEC1
	CALL	_usbc_out
	MOVLW	0x04
	ADDWF	FSR1L, F
_00353_DS_:
;	.line	253; src/usb_pic18.c	return;
	BRA	_00369_DS_
_00355_DS_:
;	.line	255; src/usb_pic18.c	if (ep == 2u && !in) {
	MOVF	r0x01, W
	XORLW	0x02
	BNZ	_00369_DS_
	MOVF	r0x00, W
	BNZ	_00369_DS_
;	.line	256; src/usb_pic18.c	n = BD_EP2_OUT.cnt;
	MOVFF	(_usb_bdt + 17), r0x00
;	.line	257; src/usb_pic18.c	for (i = 0; i < n; i++) {
	CLRF	r0x01
_00367_DS_:
	MOVF	r0x00, W
	SUBWF	r0x01, W
	BC	_00356_DS_
;	.line	258; src/usb_pic18.c	usb_cdc_rx_byte(ep2_out_buf[i]);
	MOVLW	LOW(_ep2_out_buf)
	ADDWF	r0x01, W
	MOVWF	r0x02
	CLRF	r0x03
	MOVLW	HIGH(_ep2_out_buf)
	ADDWFC	r0x03, F
	MOVFF	r0x02, FSR0L
	MOVFF	r0x03, FSR0H
	MOVFF	INDF0, r0x02
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	CALL	_usb_cdc_rx_byte
	MOVF	POSTINC1, F
;	.line	257; src/usb_pic18.c	for (i = 0; i < n; i++) {
	INCF	r0x01, F
	BRA	_00367_DS_
_00356_DS_:
	BANKSEL	_ep2_out_toggle
;	.line	260; src/usb_pic18.c	ep2_out_toggle ^= 1u;
	BTG	_ep2_out_toggle, 0, B
;	.line	261; src/usb_pic18.c	arm_ep2_out();
	CALL	_arm_ep2_out
_00369_DS_:
;	.line	264; src/usb_pic18.c	}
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
S_usb_pic18__bus_reset	code
_bus_reset:
;	.line	205; src/usb_pic18.c	static void bus_reset(void)
	MOVFF	r0x00, POSTDEC1
;	.line	207; src/usb_pic18.c	if (usb_configured()) {
	CALL	_usb_configured
	MOVWF	r0x00
	MOVF	r0x00, W
	BZ	_00338_DS_
;	.line	208; src/usb_pic18.c	app_stop(HMV_STATUS_ERROR_STOP); /* host gone: stop the wheels */
	MOVLW	0x04
	MOVWF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
_00338_DS_:
;	.line	210; src/usb_pic18.c	UEIR = 0;
	CLRF	_UEIR
;	.line	211; src/usb_pic18.c	UEP1 = 0;
	CLRF	_UEP1
;	.line	212; src/usb_pic18.c	UEP2 = 0;
	CLRF	_UEP2
;	.line	213; src/usb_pic18.c	UADDR = 0;
	CLRF	_UADDR
_00339_DS_:
;	.line	214; src/usb_pic18.c	while (UIRbits.TRNIF) {
	BTFSS	_UIRbits, 3
	BRA	_00341_DS_
;	.line	215; src/usb_pic18.c	UIRbits.TRNIF = 0; /* flush the USTAT FIFO */
	BCF	_UIRbits, 3
	BRA	_00339_DS_
_00341_DS_:
;	.line	217; src/usb_pic18.c	usbc_reset();
	CALL	_usbc_reset
;	.line	218; src/usb_pic18.c	usbhw_configure(0);
	MOVLW	0x00
	CLRF	POSTDEC1
	CALL	_usbhw_configure
	MOVF	POSTINC1, F
	BANKSEL	(_usb_bdt + 4)
;	.line	219; src/usb_pic18.c	BD_EP0_IN.stat = 0;
	CLRF	(_usb_bdt + 4), B
;	.line	220; src/usb_pic18.c	arm_ep0_out();
	CALL	_arm_ep0_out
;	.line	221; src/usb_pic18.c	UEP0 = UEP_CONTROL;
	MOVLW	0x16
	MOVWF	_UEP0
;	.line	222; src/usb_pic18.c	UCONbits.PKTDIS = 0;
	BCF	_UCONbits, 4
;	.line	223; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_pic18__pump_tx	code
_pump_tx:
;	.line	184; src/usb_pic18.c	static void pump_tx(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
;	.line	187; src/usb_pic18.c	if (!usb_configured() || (halted & 0x04u) || (BD_EP2_IN.stat & BD_UOWN)) {
	CALL	_usb_configured
	MOVWF	r0x00
	MOVF	r0x00, W
	BZ	_00285_DS_
; #	MOVFF	_halted, r0x00
; #	BTFSC	r0x00, 2
; #;#	GOTO	_00285_DS_
; #;#	BTFSS	(_usb_bdt + 20), 7
; #;#	GOTO	_00303_DS_
; #;#	GOTO	_00295_DS_
; #;#	CLRF	r0x00
; #	GOTO	_00285_DS_
; #	BTFSC	(_usb_bdt + 20), 7
; #	GOTO	_00295_DS_
;	.line	188; src/usb_pic18.c	return;
	MOVFF	_halted, r0x00
;	.line	191; src/usb_pic18.c	while (tx_head != tx_tail && n < (uint8_t)(USB_CDC_BULK_SIZE - 1u)) {
	BTFSC	r0x00, 2
	BRA	_10454_DS_
	BANKSEL	(_usb_bdt + 20)
	BTFSC	(_usb_bdt + 20), 7
_10454_DS_:
_00285_DS_:
	BRA	_00295_DS_
	CLRF	r0x00
_00290_DS_:
	BANKSEL	_tx_head
	MOVF	_tx_head, W, B
	BANKSEL	_tx_tail
	XORWF	_tx_tail, W, B
	BZ	_00292_DS_
	MOVLW	0x3f
	SUBWF	r0x00, W
	BC	_00292_DS_
;	.line	192; src/usb_pic18.c	ep2_in_buf[n] = tx_buf[tx_tail & (TX_SIZE - 1u)];
	MOVLW	LOW(_ep2_in_buf)
	ADDWF	r0x00, W
	MOVWF	r0x01
	CLRF	r0x02
	MOVLW	HIGH(_ep2_in_buf)
	ADDWFC	r0x02, F
	MOVFF	_tx_tail, r0x03
	CLRF	r0x04
	BCF	r0x03, 7
	MOVLW	LOW(_tx_buf)
	ADDWF	r0x03, F
	MOVLW	HIGH(_tx_buf)
	ADDWFC	r0x04, F
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, FSR0H
	MOVFF	INDF0, r0x03
	MOVFF	r0x01, FSR0L
	MOVFF	r0x02, FSR0H
	MOVFF	r0x03, INDF0
	BANKSEL	_tx_tail
;	.line	193; src/usb_pic18.c	tx_tail++;
	INCF	_tx_tail, F, B
;	.line	194; src/usb_pic18.c	n++;
	INCF	r0x00, F
	BRA	_00290_DS_
_00292_DS_:
;	.line	196; src/usb_pic18.c	if (n == 0u) {
	MOVF	r0x00, W
;	.line	197; src/usb_pic18.c	return;
	BZ	_00295_DS_
;	.line	199; src/usb_pic18.c	BD_EP2_IN.cnt = n;
	MOVF	r0x00, W
	BANKSEL	(_usb_bdt + 21)
	MOVWF	(_usb_bdt + 21), B
	BANKSEL	_ep2_in_toggle
;	.line	200; src/usb_pic18.c	BD_EP2_IN.stat = (uint8_t)(BD_UOWN | BD_DTSEN | (ep2_in_toggle ? BD_DTS : 0u));
	MOVF	_ep2_in_toggle, W, B
	BZ	_00297_DS_
	MOVLW	0x40
	MOVWF	r0x00
	BRA	_00298_DS_
_00297_DS_:
	CLRF	r0x00
_00298_DS_:
	MOVLW	0x88
	IORWF	r0x00, F
	MOVF	r0x00, W
	BANKSEL	(_usb_bdt + 20)
	MOVWF	(_usb_bdt + 20), B
	BANKSEL	_ep2_in_toggle
;	.line	201; src/usb_pic18.c	ep2_in_toggle ^= 1u;
	BTG	_ep2_in_toggle, 0, B
_00295_DS_:
;	.line	202; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_pic18__usb_cdc_send	code
_usb_cdc_send:
;	.line	169; src/usb_pic18.c	void usb_cdc_send(const uint8_t *data, uint8_t len)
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
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	172; src/usb_pic18.c	if (!usb_configured()) {
	CALL	_usb_configured
	MOVWF	r0x04
; #	MOVF	r0x04, W
; #	BTFSS	STATUS, 2
; #	GOTO	_00266_DS_
; #	GOTO	_00261_DS_
; #	CLRF	r0x04
;	.line	173; src/usb_pic18.c	return;
	MOVF	r0x04, W
;	.line	175; src/usb_pic18.c	for (i = 0; i < len; i++) {
	BZ	_00261_DS_
	CLRF	r0x04
_00259_DS_:
	MOVF	r0x03, W
	SUBWF	r0x04, W
	BC	_00261_DS_
	BANKSEL	_tx_tail
;	.line	176; src/usb_pic18.c	if ((uint8_t)(tx_head - tx_tail) >= TX_SIZE) {
	MOVF	_tx_tail, W, B
	BANKSEL	_tx_head
	SUBWF	_tx_head, W, B
	MOVWF	r0x05
	MOVLW	0x80
; #	SUBWF	r0x05, W
; #	BTFSS	STATUS, 0
; #	GOTO	_00256_DS_
; #	GOTO	_00261_DS_
; #	MOVFF	_tx_head, r0x05
;	.line	177; src/usb_pic18.c	return; /* host not reading: drop */
	SUBWF	r0x05, W
;	.line	179; src/usb_pic18.c	tx_buf[tx_head & (TX_SIZE - 1u)] = data[i];
	BC	_00261_DS_
	MOVFF	_tx_head, r0x05
	CLRF	r0x06
	BCF	r0x05, 7
	MOVLW	LOW(_tx_buf)
	ADDWF	r0x05, F
	MOVLW	HIGH(_tx_buf)
	ADDWFC	r0x06, F
	MOVF	r0x04, W
	ADDWF	r0x00, W
	MOVWF	r0x07
	CLRF	WREG
	ADDWFC	r0x01, W
	MOVWF	r0x08
	CLRF	WREG
	ADDWFC	r0x02, W
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	CALL	__gptrget1
	MOVWF	r0x07
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, FSR0H
	MOVFF	r0x07, INDF0
	BANKSEL	_tx_head
;	.line	180; src/usb_pic18.c	tx_head++;
	INCF	_tx_head, F, B
;	.line	175; src/usb_pic18.c	for (i = 0; i < len; i++) {
	INCF	r0x04, F
	BRA	_00259_DS_
_00261_DS_:
;	.line	182; src/usb_pic18.c	}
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
S_usb_pic18__usb_configured	code
_usb_configured:
;	.line	164; src/usb_pic18.c	uint8_t usb_configured(void)
	MOVFF	r0x00, POSTDEC1
	BANKSEL	(_usbc + 13)
;	.line	166; src/usb_pic18.c	return (uint8_t)(usbc.configuration != 0u);
	MOVF	(_usbc + 13), W, B
	BSF	STATUS, 0
	TSTFSZ	WREG
	BCF	STATUS, 0
	CLRF	r0x00
	RLCF	r0x00, F
	MOVF	r0x00, W
	BSF	STATUS, 0
	TSTFSZ	WREG
	BCF	STATUS, 0
	CLRF	r0x00
	RLCF	r0x00, F
	MOVF	r0x00, W
;	.line	167; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_pic18__usbhw_ep_set_halt	code
_usbhw_ep_set_halt:
;	.line	135; src/usb_pic18.c	void usbhw_ep_set_halt(uint8_t ep, uint8_t halt)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
;	.line	137; src/usb_pic18.c	uint8_t bit = halt_bit(ep);
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_halt_bit
	MOVWF	r0x02
	MOVF	POSTINC1, F
;	.line	138; src/usb_pic18.c	if (halt) {
	MOVF	r0x01, W
	BZ	_00210_DS_
;	.line	139; src/usb_pic18.c	halted |= bit;
	MOVF	r0x02, W
	BANKSEL	_halted
	IORWF	_halted, F, B
;	.line	140; src/usb_pic18.c	if (ep == USB_CDC_OUT_EP) {
	MOVF	r0x00, W
	XORLW	0x02
	BNZ	_00201_DS_
;	.line	141; src/usb_pic18.c	BD_EP2_OUT.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
	MOVLW	0x84
	BANKSEL	(_usb_bdt + 16)
	MOVWF	(_usb_bdt + 16), B
	BRA	_00212_DS_
_00201_DS_:
;	.line	142; src/usb_pic18.c	} else if (ep == USB_CDC_IN_EP) {
	MOVF	r0x00, W
	XORLW	0x82
	BNZ	_00198_DS_
;	.line	143; src/usb_pic18.c	BD_EP2_IN.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
	MOVLW	0x84
	BANKSEL	(_usb_bdt + 20)
	MOVWF	(_usb_bdt + 20), B
	BRA	_00212_DS_
_00198_DS_:
;	.line	145; src/usb_pic18.c	BD_EP1_IN.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
	MOVLW	0x84
	BANKSEL	(_usb_bdt + 12)
	MOVWF	(_usb_bdt + 12), B
	BRA	_00212_DS_
_00210_DS_:
;	.line	149; src/usb_pic18.c	halted &= (uint8_t)~bit;
	COMF	r0x02, F
	MOVF	r0x02, W
	BANKSEL	_halted
	ANDWF	_halted, F, B
;	.line	150; src/usb_pic18.c	if (ep == USB_CDC_OUT_EP) {
	MOVF	r0x00, W
	XORLW	0x02
	BNZ	_00207_DS_
_00241_DS_:
	BANKSEL	(_usb_bdt + 16)
;	.line	151; src/usb_pic18.c	BD_EP2_OUT.stat = 0;
	CLRF	(_usb_bdt + 16), B
	BANKSEL	_ep2_out_toggle
;	.line	152; src/usb_pic18.c	ep2_out_toggle = 0;
	CLRF	_ep2_out_toggle, B
;	.line	153; src/usb_pic18.c	arm_ep2_out();
	CALL	_arm_ep2_out
	BRA	_00212_DS_
_00207_DS_:
;	.line	154; src/usb_pic18.c	} else if (ep == USB_CDC_IN_EP) {
	MOVF	r0x00, W
	XORLW	0x82
	BNZ	_00204_DS_
_00243_DS_:
	BANKSEL	(_usb_bdt + 20)
;	.line	155; src/usb_pic18.c	BD_EP2_IN.stat = 0;
	CLRF	(_usb_bdt + 20), B
	BANKSEL	_ep2_in_toggle
;	.line	156; src/usb_pic18.c	ep2_in_toggle = 0;
	CLRF	_ep2_in_toggle, B
	BRA	_00212_DS_
_00204_DS_:
	BANKSEL	(_usb_bdt + 12)
;	.line	158; src/usb_pic18.c	BD_EP1_IN.stat = 0;
	CLRF	(_usb_bdt + 12), B
_00212_DS_:
;	.line	161; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_pic18__usbhw_ep_halted	code
_usbhw_ep_halted:
;	.line	130; src/usb_pic18.c	uint8_t usbhw_ep_halted(uint8_t ep)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
;	.line	132; src/usb_pic18.c	return (uint8_t)((halted & halt_bit(ep)) != 0u);
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_halt_bit
	MOVWF	r0x00
	MOVF	POSTINC1, F
	BANKSEL	_halted
	MOVF	_halted, W, B
	ANDWF	r0x00, F
	MOVF	r0x00, W
	BSF	STATUS, 0
	TSTFSZ	WREG
	BCF	STATUS, 0
	CLRF	r0x00
	RLCF	r0x00, F
	MOVF	r0x00, W
	BSF	STATUS, 0
	TSTFSZ	WREG
	BCF	STATUS, 0
	CLRF	r0x00
	RLCF	r0x00, F
	MOVF	r0x00, W
;	.line	133; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_pic18__halt_bit	code
_halt_bit:
;	.line	122; src/usb_pic18.c	static uint8_t halt_bit(uint8_t ep)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
;	.line	124; src/usb_pic18.c	if (ep == USB_CDC_NOTIFY_EP) return 0x01u;
	MOVF	r0x00, W
	XORLW	0x81
	BNZ	_00163_DS_
	MOVLW	0x01
	BRA	_00168_DS_
_00163_DS_:
;	.line	125; src/usb_pic18.c	if (ep == USB_CDC_OUT_EP) return 0x02u;
	MOVF	r0x00, W
	XORLW	0x02
	BNZ	_00165_DS_
	MOVLW	0x02
	BRA	_00168_DS_
_00165_DS_:
;	.line	126; src/usb_pic18.c	if (ep == USB_CDC_IN_EP) return 0x04u;
	MOVF	r0x00, W
	XORLW	0x82
	BNZ	_00167_DS_
	MOVLW	0x04
	BRA	_00168_DS_
_00167_DS_:
;	.line	127; src/usb_pic18.c	return 0;
	CLRF	WREG
_00168_DS_:
;	.line	128; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_pic18__usbhw_configure	code
_usbhw_configure:
;	.line	99; src/usb_pic18.c	void usbhw_configure(uint8_t config)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	BANKSEL	_halted
;	.line	101; src/usb_pic18.c	halted = 0;
	CLRF	_halted, B
	BANKSEL	_tx_tail
;	.line	102; src/usb_pic18.c	tx_head = tx_tail = 0;
	CLRF	_tx_tail, B
	BANKSEL	_tx_head
	CLRF	_tx_head, B
	BANKSEL	_ep2_in_toggle
;	.line	103; src/usb_pic18.c	ep2_in_toggle = 0;
	CLRF	_ep2_in_toggle, B
	BANKSEL	_ep2_out_toggle
;	.line	104; src/usb_pic18.c	ep2_out_toggle = 0;
	CLRF	_ep2_out_toggle, B
	BANKSEL	(_usb_bdt + 12)
;	.line	105; src/usb_pic18.c	BD_EP1_IN.stat = 0;
	CLRF	(_usb_bdt + 12), B
; removed redundant BANKSEL
;	.line	106; src/usb_pic18.c	BD_EP2_IN.stat = 0;
	CLRF	(_usb_bdt + 20), B
; removed redundant BANKSEL
;	.line	107; src/usb_pic18.c	BD_EP2_OUT.stat = 0;
	CLRF	(_usb_bdt + 16), B
;	.line	108; src/usb_pic18.c	if (config) {
	MOVF	r0x00, W
	BZ	_00155_DS_
;	.line	109; src/usb_pic18.c	BD_EP1_IN.adrl = (uint8_t)(EP1_IN_ADDR & 0xFFu);
	MOVLW	0x30
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 14), B
;	.line	110; src/usb_pic18.c	BD_EP1_IN.adrh = (uint8_t)(EP1_IN_ADDR >> 8);
	MOVLW	0x04
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 15), B
;	.line	111; src/usb_pic18.c	BD_EP2_IN.adrl = (uint8_t)(EP2_IN_ADDR & 0xFFu);
	MOVLW	0x80
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 22), B
;	.line	112; src/usb_pic18.c	BD_EP2_IN.adrh = (uint8_t)(EP2_IN_ADDR >> 8);
	MOVLW	0x04
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 23), B
;	.line	113; src/usb_pic18.c	arm_ep2_out();
	CALL	_arm_ep2_out
;	.line	114; src/usb_pic18.c	UEP1 = UEP_IN_ONLY;
	MOVLW	0x1a
	MOVWF	_UEP1
;	.line	115; src/usb_pic18.c	UEP2 = UEP_IN_OUT;
	MOVLW	0x1e
	MOVWF	_UEP2
	BRA	_00157_DS_
_00155_DS_:
;	.line	117; src/usb_pic18.c	UEP1 = 0;
	CLRF	_UEP1
;	.line	118; src/usb_pic18.c	UEP2 = 0;
	CLRF	_UEP2
_00157_DS_:
;	.line	120; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_pic18__usbhw_set_address	code
_usbhw_set_address:
;	.line	94; src/usb_pic18.c	void usbhw_set_address(uint8_t addr)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVLW	0x02
	MOVFF	PLUSW2, _UADDR
;	.line	97; src/usb_pic18.c	}
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_usb_pic18__usbhw_ep0_stall	code
_usbhw_ep0_stall:
	BANKSEL	(_usb_bdt + 5)
;	.line	90; src/usb_pic18.c	BD_EP0_IN.cnt = 0;
	CLRF	(_usb_bdt + 5), B
;	.line	91; src/usb_pic18.c	BD_EP0_IN.stat = (uint8_t)(BD_UOWN | BD_BSTALL);
	MOVLW	0x84
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 4), B
;	.line	92; src/usb_pic18.c	}
	RETURN	

; ; Starting pCode block
S_usb_pic18__usbhw_ep0_send	code
_usbhw_ep0_send:
;	.line	76; src/usb_pic18.c	void usbhw_ep0_send(const uint8_t *data, uint8_t len, uint8_t data1)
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
	MOVLW	0x06
	MOVFF	PLUSW2, r0x04
;	.line	79; src/usb_pic18.c	for (i = 0; i < len; i++) {
	CLRF	r0x05
_00120_DS_:
	MOVF	r0x03, W
	SUBWF	r0x05, W
	BC	_00118_DS_
;	.line	80; src/usb_pic18.c	ep0_in_buf[i] = data[i];
	MOVLW	LOW(_ep0_in_buf)
	ADDWF	r0x05, W
	MOVWF	r0x06
	CLRF	r0x07
	MOVLW	HIGH(_ep0_in_buf)
	ADDWFC	r0x07, F
	MOVF	r0x05, W
	ADDWF	r0x00, W
	MOVWF	r0x08
	CLRF	WREG
	ADDWFC	r0x01, W
	MOVWF	r0x09
	CLRF	WREG
	ADDWFC	r0x02, W
	MOVFF	r0x08, FSR0L
	MOVFF	r0x09, PRODL
	CALL	__gptrget1
	MOVWF	r0x08
	MOVFF	r0x06, FSR0L
	MOVFF	r0x07, FSR0H
	MOVFF	r0x08, INDF0
;	.line	79; src/usb_pic18.c	for (i = 0; i < len; i++) {
	INCF	r0x05, F
	BRA	_00120_DS_
_00118_DS_:
;	.line	82; src/usb_pic18.c	BD_EP0_IN.cnt = len;
	MOVF	r0x03, W
	BANKSEL	(_usb_bdt + 5)
	MOVWF	(_usb_bdt + 5), B
;	.line	83; src/usb_pic18.c	BD_EP0_IN.adrl = (uint8_t)(EP0_IN_ADDR & 0xFFu);
	MOVLW	0x28
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 6), B
;	.line	84; src/usb_pic18.c	BD_EP0_IN.adrh = (uint8_t)(EP0_IN_ADDR >> 8);
	MOVLW	0x04
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 7), B
;	.line	85; src/usb_pic18.c	BD_EP0_IN.stat = (uint8_t)(BD_UOWN | BD_DTSEN | (data1 ? BD_DTS : 0u));
	MOVF	r0x04, W
	BZ	_00124_DS_
	MOVLW	0x40
	MOVWF	r0x00
	BRA	_00125_DS_
_00124_DS_:
	CLRF	r0x00
_00125_DS_:
	MOVLW	0x88
	IORWF	r0x00, F
	MOVF	r0x00, W
	BANKSEL	(_usb_bdt + 4)
	MOVWF	(_usb_bdt + 4), B
;	.line	86; src/usb_pic18.c	}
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
S_usb_pic18__arm_ep2_out	code
_arm_ep2_out:
;	.line	67; src/usb_pic18.c	static void arm_ep2_out(void)
	MOVFF	r0x00, POSTDEC1
; #	MOVLW	0x40
; #	MOVWF	(_usb_bdt + 17), B
; #	MOVLW	0x40
;	.line	69; src/usb_pic18.c	BD_EP2_OUT.cnt = USB_CDC_BULK_SIZE;
	MOVLW	0x40
	BANKSEL	(_usb_bdt + 17)
;	.line	70; src/usb_pic18.c	BD_EP2_OUT.adrl = (uint8_t)(EP2_OUT_ADDR & 0xFFu);
	MOVWF	(_usb_bdt + 17), B
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 18), B
;	.line	71; src/usb_pic18.c	BD_EP2_OUT.adrh = (uint8_t)(EP2_OUT_ADDR >> 8);
	MOVLW	0x04
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 19), B
	BANKSEL	_ep2_out_toggle
;	.line	72; src/usb_pic18.c	BD_EP2_OUT.stat = (uint8_t)(BD_UOWN | BD_DTSEN | (ep2_out_toggle ? BD_DTS : 0u));
	MOVF	_ep2_out_toggle, W, B
	BZ	_00112_DS_
	MOVLW	0x40
	MOVWF	r0x00
	BRA	_00113_DS_
_00112_DS_:
	CLRF	r0x00
_00113_DS_:
	MOVLW	0x88
	IORWF	r0x00, F
	MOVF	r0x00, W
	BANKSEL	(_usb_bdt + 16)
	MOVWF	(_usb_bdt + 16), B
;	.line	73; src/usb_pic18.c	}
	MOVFF	PREINC1, r0x00
	RETURN	

; ; Starting pCode block
S_usb_pic18__arm_ep0_out	code
_arm_ep0_out:
;	.line	61; src/usb_pic18.c	BD_EP0_OUT.cnt = USB_EP0_SIZE;
	MOVLW	0x08
	BANKSEL	(_usb_bdt + 1)
	MOVWF	(_usb_bdt + 1), B
;	.line	62; src/usb_pic18.c	BD_EP0_OUT.adrl = (uint8_t)(EP0_OUT_ADDR & 0xFFu);
	MOVLW	0x20
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 2), B
;	.line	63; src/usb_pic18.c	BD_EP0_OUT.adrh = (uint8_t)(EP0_OUT_ADDR >> 8);
	MOVLW	0x04
; removed redundant BANKSEL
	MOVWF	(_usb_bdt + 3), B
;	.line	64; src/usb_pic18.c	BD_EP0_OUT.stat = BD_UOWN;
	MOVLW	0x80
; removed redundant BANKSEL
	MOVWF	_usb_bdt, B
;	.line	65; src/usb_pic18.c	}
	RETURN	



; Statistics:
; code size:	 1794 (0x0702) bytes ( 1.37%)
;           	  897 (0x0381) words
; udata size:	  310 (0x0136) bytes (17.30%)
; access size:	   10 (0x000a) bytes


	end
