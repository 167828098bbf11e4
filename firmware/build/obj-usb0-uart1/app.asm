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
	global	_app_stop
	global	_app_init
	global	_app_link_init
	global	_app_handle
	global	_app_link_rx
	global	_app_link_tick
	global	_app_tick
	global	_app

;--------------------------------------------------------
; extern variables in this module
;--------------------------------------------------------
	extern	__gptrput1
	extern	__gptrput2
	extern	__gptrget1
	extern	__gptrget2
	extern	_enc_left
	extern	_enc_right
	extern	_hmv_encode_ack
	extern	_hmv_encode_version
	extern	_hmv_encode_encoders
	extern	_hmv_encode_status
	extern	_hmv_encode_error
	extern	_hmv_decode_set_speed
	extern	_hmv_decode_servo_power
	extern	_hmv_decode_set_timeout
	extern	_hmv_type_payload_len
	extern	_hmv_parser_init
	extern	_hmv_parser_push
	extern	_hmv_parser_next
	extern	_hmv_parser_flush
	extern	_hmv_parser_pending
	extern	_hmv_parser_errors
	extern	_cmdto_init
	extern	_cmdto_set_period
	extern	_cmdto_kick
	extern	_cmdto_disarm
	extern	_cmdto_tick
	extern	_board_servo_power
	extern	_board_set_pulses_us
	extern	_board_read_encoders
	extern	_board_reset_encoders
	extern	_board_link_send
	extern	_board_usb_configured
	extern	_enc_init
	extern	_enc_set_direction
	extern	_servo_pulse_us

;--------------------------------------------------------
;	Equates to used internal registers
;--------------------------------------------------------
STATUS	equ	0xfd8
PCL	equ	0xff9
PCLATH	equ	0xffa
PCLATU	equ	0xffb
WREG	equ	0xfe8
FSR0L	equ	0xfe9
FSR1L	equ	0xfe1
FSR2L	equ	0xfd9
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

udata_app_0	udata
_rx_frame	res	19

udata_app_1	udata
_app	res	15

udata_app_2	udata
_app_handle_ver_65536_74	res	4

udata_app_3	udata
_app_handle_sp_65536_74	res	4

udata_app_4	udata
_app_handle_enc_65536_74	res	12

udata_app_5	udata
_app_handle_on_65536_74	res	1

udata_app_6	udata
_app_handle_ms_65536_74	res	2

udata_app_7	udata
_app_handle_st_65536_74	res	16

udata_app_8	udata
_tx_frame	res	22

;--------------------------------------------------------
; global & static initialisations
;--------------------------------------------------------
; I code from now on!
; ; Starting pCode block
S_app__app_tick	code
_app_tick:
;	.line	204; src/app.c	void app_tick(uint16_t dt_ms)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
;	.line	206; src/app.c	if (cmdto_tick(&app.timeout, dt_ms)) {
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app + 10)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app + 10)
	MOVWF	POSTDEC1
	CALL	_cmdto_tick
	MOVWF	r0x00
	MOVLW	0x05
	ADDWF	FSR1L, F
	MOVF	r0x00, W
	BZ	_00307_DS_
;	.line	207; src/app.c	app.timeouts++;
	MOVFF	(_app + 8), r0x00
	MOVFF	(_app + 9), r0x01
	INFSNZ	r0x00, F
	INCF	r0x01, F
	MOVF	r0x00, W
	BANKSEL	(_app + 8)
	MOVWF	(_app + 8), B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_app + 9), B
;	.line	208; src/app.c	app_stop(HMV_STATUS_TIMED_OUT);
	MOVLW	0x02
	MOVWF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
_00307_DS_:
;	.line	210; src/app.c	}
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_app__app_link_tick	code
_app_link_tick:
;	.line	187; src/app.c	void app_link_tick(app_link_t *l, uint16_t dt_ms)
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
;	.line	189; src/app.c	if (hmv_parser_pending(&l->parser) == 0u) {
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_parser_pending
	MOVWF	r0x05
	MOVLW	0x03
	ADDWF	FSR1L, F
	MOVF	r0x05, W
	BNZ	_00276_DS_
;	.line	190; src/app.c	l->idle_ms = 0;
	MOVF	r0x00, W
	ADDLW	0x2b
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	CLRF	POSTDEC1
	CLRF	PRODH
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	CALL	__gptrput2
;	.line	191; src/app.c	return;
	BRA	_00282_DS_
_00276_DS_:
;	.line	193; src/app.c	l->idle_ms = (uint16_t)(l->idle_ms + dt_ms);
	MOVF	r0x00, W
	ADDLW	0x2b
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x07
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	CALL	__gptrget2
	MOVFF	PRODL, r0x09
	ADDWF	r0x03, F
	MOVF	r0x09, W
	ADDWFC	r0x04, F
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, PRODH
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrput2
;	.line	194; src/app.c	if (l->idle_ms >= HMV_INTERBYTE_TIMEOUT_MS) {
	MOVLW	0x00
	SUBWF	r0x04, W
	BNZ	_00300_DS_
	MOVLW	0x14
	SUBWF	r0x03, W
_00300_DS_:
	BNC	_00282_DS_
;	.line	195; src/app.c	l->idle_ms = 0;
	CLRF	POSTDEC1
	CLRF	PRODH
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrput2
_00277_DS_:
;	.line	196; src/app.c	while (hmv_parser_flush(&l->parser, &rx_frame)) {
	MOVLW	0x80
; #	MOVWF	r0x05
; #	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_rx_frame)
	MOVWF	POSTDEC1
	MOVLW	LOW(_rx_frame)
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_parser_flush
	MOVWF	r0x03
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x03, W
	BZ	_00279_DS_
;	.line	197; src/app.c	check_link_errors(l);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_check_link_errors
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	198; src/app.c	answer(l);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_answer
	MOVLW	0x03
	ADDWF	FSR1L, F
	BRA	_00277_DS_
_00279_DS_:
;	.line	200; src/app.c	check_link_errors(l);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_check_link_errors
	MOVLW	0x03
	ADDWF	FSR1L, F
_00282_DS_:
;	.line	202; src/app.c	}
	MOVFF	PREINC1, r0x09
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
S_app__app_link_rx	code
_app_link_rx:
;	.line	176; src/app.c	void app_link_rx(app_link_t *l, uint8_t byte)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	178; src/app.c	l->idle_ms = 0;
	MOVF	r0x00, W
	ADDLW	0x2b
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x02, W
	CLRF	POSTDEC1
	CLRF	PRODH
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	CALL	__gptrput2
;	.line	179; src/app.c	hmv_parser_push(&l->parser, byte);
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_parser_push
	MOVLW	0x04
	ADDWF	FSR1L, F
_00267_DS_:
;	.line	180; src/app.c	while (hmv_parser_next(&l->parser, &rx_frame)) {
	MOVLW	0x80
; #	MOVWF	r0x05
; #	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_rx_frame)
	MOVWF	POSTDEC1
	MOVLW	LOW(_rx_frame)
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_parser_next
	MOVWF	r0x03
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x03, W
	BZ	_00269_DS_
;	.line	181; src/app.c	check_link_errors(l);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_check_link_errors
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	182; src/app.c	answer(l);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_answer
	MOVLW	0x03
	ADDWF	FSR1L, F
	BRA	_00267_DS_
_00269_DS_:
;	.line	184; src/app.c	check_link_errors(l);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_check_link_errors
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	185; src/app.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_app__answer	code
_answer:
;	.line	168; src/app.c	static void answer(app_link_t *l)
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
;	.line	170; src/app.c	uint8_t n = app_handle(l, &rx_frame, tx_frame, (uint8_t)sizeof(tx_frame));
	MOVLW	0x16
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_tx_frame)
	MOVWF	POSTDEC1
	MOVLW	LOW(_tx_frame)
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_rx_frame)
	MOVWF	POSTDEC1
	MOVLW	LOW(_rx_frame)
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_app_handle
	MOVWF	r0x03
	MOVLW	0x0a
	ADDWF	FSR1L, F
	MOVFF	r0x03, r0x04
;	.line	171; src/app.c	if (n != 0u) {
	MOVF	r0x03, W
	BZ	_00262_DS_
;	.line	172; src/app.c	board_link_send(l->id, tx_frame, n);
	MOVLW	0x26
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
	MOVWF	r0x00
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_tx_frame)
	MOVWF	POSTDEC1
	MOVLW	LOW(_tx_frame)
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_board_link_send
	MOVLW	0x05
	ADDWF	FSR1L, F
_00262_DS_:
;	.line	174; src/app.c	}
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_app__check_link_errors	code
_check_link_errors:
;	.line	154; src/app.c	static void check_link_errors(app_link_t *l)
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
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
;	.line	156; src/app.c	hmv_counter_t bad = hmv_parser_errors(&l->parser);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_parser_errors
	MOVWF	r0x03
	MOVFF	PRODL, r0x04
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	157; src/app.c	hmv_counter_t unknown = l->parser.stats.unknown_type;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x06
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x07
	MOVLW	0x0a
	ADDWF	r0x05, F
	MOVLW	0x00
	ADDWFC	r0x06, F
	ADDWFC	r0x07, F
	MOVFF	r0x05, FSR0L
	MOVFF	r0x06, PRODL
	MOVF	r0x07, W
	CALL	__gptrget2
	MOVWF	r0x05
	MOVFF	PRODL, r0x06
;	.line	158; src/app.c	if (bad != l->bad_seen || unknown != l->unknown_seen) {
	MOVF	r0x00, W
	ADDLW	0x27
	MOVWF	r0x07
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVWF	r0x09
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	CALL	__gptrget2
	MOVWF	r0x0a
	MOVFF	PRODL, r0x0b
	MOVF	r0x03, W
	XORWF	r0x0a, W
	BNZ	_00252_DS_
	MOVF	r0x04, W
	XORWF	r0x0b, W
	BZ	_00253_DS_
_00252_DS_:
	BRA	_00243_DS_
_00253_DS_:
	MOVF	r0x00, W
	ADDLW	0x29
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget2
	MOVWF	r0x0a
	MOVFF	PRODL, r0x0b
	MOVF	r0x05, W
	XORWF	r0x0a, W
	BNZ	_00243_DS_
	MOVF	r0x06, W
	XORWF	r0x0b, W
	BZ	_00246_DS_
_00243_DS_:
;	.line	159; src/app.c	l->bad_seen = bad;
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, PRODH
	MOVFF	r0x07, FSR0L
	MOVFF	r0x08, PRODL
	MOVF	r0x09, W
	CALL	__gptrput2
;	.line	160; src/app.c	l->unknown_seen = unknown;
	MOVLW	0x29
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x05, POSTDEC1
	MOVFF	r0x06, PRODH
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput2
;	.line	161; src/app.c	app_stop(HMV_STATUS_ERROR_STOP);
	MOVLW	0x04
	MOVWF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
_00246_DS_:
;	.line	163; src/app.c	}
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
S_app__app_handle	code
_app_handle:
;	.line	56; src/app.c	uint8_t app_handle(app_link_t *l, const hmv_frame_t *req, uint8_t *reply, uint8_t cap)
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
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
	MOVLW	0x06
	MOVFF	PLUSW2, r0x04
	MOVLW	0x07
	MOVFF	PLUSW2, r0x05
	MOVLW	0x08
	MOVFF	PLUSW2, r0x06
	MOVLW	0x09
	MOVFF	PLUSW2, r0x07
	MOVLW	0x0a
	MOVFF	PLUSW2, r0x08
	MOVLW	0x0b
	MOVFF	PLUSW2, r0x09
;	.line	66; src/app.c	if (req->type >= 0x80u) {
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVLW	0x80
	SUBWF	r0x0a, W
	BNC	_00131_DS_
;	.line	67; src/app.c	return error_reply(req, HMV_ERR_NOT_REQUEST, reply, cap);
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVLW	0x03
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_error_reply
	MOVWF	r0x0b
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0b, W
	GOTO	_00165_DS_
_00131_DS_:
;	.line	69; src/app.c	expected = hmv_type_payload_len(req->type);
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	CALL	_hmv_type_payload_len
	MOVWF	r0x0a
	MOVF	POSTINC1, F
;	.line	70; src/app.c	if (expected == 0xFFu || req->len != expected) {
	XORLW	0xff
	BZ	_00132_DS_
	MOVF	r0x03, W
	ADDLW	0x02
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x0c
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x0b, FSR0L
	MOVFF	r0x0c, PRODL
	CALL	__gptrget1
; #	MOVWF	r0x0b
; #	MOVF	r0x0b, W
	XORWF	r0x0a, W
	BZ	_00133_DS_
_00132_DS_:
;	.line	71; src/app.c	return error_reply(req, HMV_ERR_BAD_LENGTH, reply, cap);
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_error_reply
	MOVWF	r0x0a
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	GOTO	_00165_DS_
_00133_DS_:
;	.line	74; src/app.c	switch (req->type) {
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVLW	0x01
	SUBWF	r0x0a, W
	BTFSS	STATUS, 0
	GOTO	_00163_DS_
	MOVLW	0x09
	SUBWF	r0x0a, W
	BTFSC	STATUS, 0
	GOTO	_00163_DS_
	DECF	r0x0a, F
	CLRF	PCLATH
	CLRF	PCLATU
	RLCF	r0x0a, W
	RLCF	PCLATH, F
	RLCF	WREG, W
	RLCF	PCLATH, F
	ANDLW	0xfc
	ADDLW	LOW(_00230_DS_)
	MOVWF	POSTDEC1
	MOVLW	HIGH(_00230_DS_)
	ADDWFC	PCLATH, F
	MOVLW	UPPER(_00230_DS_)
	ADDWFC	PCLATU, F
	MOVF	PREINC1, W
	MOVWF	PCL
_00230_DS_:
	GOTO	_00135_DS_
	GOTO	_00136_DS_
	GOTO	_00146_DS_
	GOTO	_00147_DS_
	GOTO	_00148_DS_
	GOTO	_00153_DS_
	GOTO	_00157_DS_
	GOTO	_00162_DS_
_00135_DS_:
;	.line	76; src/app.c	ver.protocol = HMV_PROTOCOL_VERSION;
	MOVLW	0x01
	BANKSEL	_app_handle_ver_65536_74
	MOVWF	_app_handle_ver_65536_74, B
; removed redundant BANKSEL
;	.line	77; src/app.c	ver.fw_major = FW_VERSION_MAJOR;
	MOVWF	(_app_handle_ver_65536_74 + 1), B
; removed redundant BANKSEL
;	.line	78; src/app.c	ver.fw_minor = FW_VERSION_MINOR;
	CLRF	(_app_handle_ver_65536_74 + 2), B
	BANKSEL	(_app + 7)
;	.line	79; src/app.c	ver.transports = app.transports;
	MOVF	(_app + 7), W, B
	BANKSEL	(_app_handle_ver_65536_74 + 3)
	MOVWF	(_app_handle_ver_65536_74 + 3), B
;	.line	80; src/app.c	return hmv_encode_version(reply, cap, req->seq, &ver);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVLW	0x80
; #	MOVWF	r0x0d
; #	MOVF	r0x0d, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app_handle_ver_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app_handle_ver_65536_74)
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_version
	MOVWF	r0x0a
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	GOTO	_00165_DS_
_00136_DS_:
;	.line	83; src/app.c	hmv_decode_set_speed(req, &sp);
	MOVLW	0x80
; #	MOVWF	r0x0c
; #	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app_handle_sp_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app_handle_sp_65536_74)
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_hmv_decode_set_speed
	MOVLW	0x06
	ADDWF	FSR1L, F
;	.line	84; src/app.c	if (sp.left < HMV_SPEED_MIN || sp.left > HMV_SPEED_MAX ||
	MOVFF	_app_handle_sp_65536_74, r0x0a
	MOVFF	(_app_handle_sp_65536_74 + 1), r0x0b
	MOVF	r0x0a, W
	MOVWF	r0x0c
; #	MOVF	r0x0b, W
; #	MOVWF	r0x0d
; #	MOVF	r0x0d, W
	MOVF	r0x0b, W
	MOVWF	r0x0d
	ADDLW	0x80
	ADDLW	0x82
	BNZ	_00231_DS_
	MOVLW	0x0c
	SUBWF	r0x0c, W
_00231_DS_:
	BNC	_00137_DS_
	MOVF	r0x0d, W
	ADDLW	0x80
	ADDLW	0x7f
	BNZ	_00232_DS_
	MOVLW	0xf5
	SUBWF	r0x0c, W
_00232_DS_:
	BC	_00137_DS_
;	.line	85; src/app.c	sp.right < HMV_SPEED_MIN || sp.right > HMV_SPEED_MAX) {
	MOVFF	(_app_handle_sp_65536_74 + 2), r0x0c
	MOVFF	(_app_handle_sp_65536_74 + 3), r0x0d
	MOVF	r0x0c, W
	MOVWF	r0x0e
; #	MOVF	r0x0d, W
; #	MOVWF	r0x0f
; #	MOVF	r0x0f, W
	MOVF	r0x0d, W
	MOVWF	r0x0f
	ADDLW	0x80
	ADDLW	0x82
	BNZ	_00233_DS_
	MOVLW	0x0c
	SUBWF	r0x0e, W
_00233_DS_:
	BNC	_00137_DS_
	MOVF	r0x0f, W
	ADDLW	0x80
	ADDLW	0x7f
	BNZ	_00234_DS_
	MOVLW	0xf5
	SUBWF	r0x0e, W
_00234_DS_:
	BNC	_00138_DS_
_00137_DS_:
;	.line	86; src/app.c	return error_reply(req, HMV_ERR_RANGE, reply, cap);
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_error_reply
	MOVWF	r0x0e
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0e, W
	GOTO	_00165_DS_
_00138_DS_:
	BANKSEL	(_app + 4)
;	.line	88; src/app.c	if (!app.servo_power && (sp.left != 0 || sp.right != 0)) {
	MOVF	(_app + 4), W, B
	BNZ	_00143_DS_
	MOVF	r0x0a, W
	IORWF	r0x0b, W
	BNZ	_00142_DS_
	MOVF	r0x0c, W
	IORWF	r0x0d, W
	BZ	_00143_DS_
_00142_DS_:
;	.line	89; src/app.c	return error_reply(req, HMV_ERR_POWER_OFF, reply, cap);
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVLW	0x04
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_error_reply
	MOVWF	r0x0c
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0c, W
	GOTO	_00165_DS_
_00143_DS_:
;	.line	91; src/app.c	app.speed_left = sp.left;
	MOVF	r0x0a, W
	BANKSEL	_app
	MOVWF	_app, B
	MOVF	r0x0b, W
; removed redundant BANKSEL
	MOVWF	(_app + 1), B
	BANKSEL	(_app_handle_sp_65536_74 + 2)
;	.line	92; src/app.c	app.speed_right = sp.right;
	MOVF	(_app_handle_sp_65536_74 + 2), W, B
	BANKSEL	(_app + 2)
	MOVWF	(_app + 2), B
	BANKSEL	(_app_handle_sp_65536_74 + 3)
	MOVF	(_app_handle_sp_65536_74 + 3), W, B
	BANKSEL	(_app + 3)
	MOVWF	(_app + 3), B
;	.line	93; src/app.c	app.flags &= (uint8_t)~(HMV_STATUS_TIMED_OUT | HMV_STATUS_ERROR_STOP);
	MOVLW	0xf9
; removed redundant BANKSEL
	ANDWF	(_app + 5), W, B
; #	MOVWF	r0x0a
; #	MOVF	r0x0a, W
	MOVWF	(_app + 5), B
;	.line	94; src/app.c	cmdto_kick(&app.timeout);
	MOVLW	0x80
; #	MOVWF	r0x0c
; #	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app + 10)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app + 10)
	MOVWF	POSTDEC1
	CALL	_cmdto_kick
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	95; src/app.c	apply_speeds();
	CALL	_apply_speeds
;	.line	96; src/app.c	return hmv_encode_ack(reply, cap, req->seq, req->type);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrget1
; #	MOVWF	r0x0b
; #	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_ack
	MOVWF	r0x0a
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	GOTO	_00165_DS_
_00146_DS_:
;	.line	99; src/app.c	board_read_encoders(&enc);
	MOVLW	0x80
; #	MOVWF	r0x0c
; #	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app_handle_enc_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app_handle_enc_65536_74)
	MOVWF	POSTDEC1
	CALL	_board_read_encoders
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	100; src/app.c	return hmv_encode_encoders(reply, cap, req->seq, &enc);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVLW	0x80
; #	MOVWF	r0x0d
; #	MOVF	r0x0d, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app_handle_enc_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app_handle_enc_65536_74)
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_encoders
	MOVWF	r0x0a
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	BRA	_00165_DS_
_00147_DS_:
;	.line	103; src/app.c	app_stop(0);
	MOVLW	0x00
	CLRF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
;	.line	104; src/app.c	return hmv_encode_ack(reply, cap, req->seq, req->type);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrget1
; #	MOVWF	r0x0b
; #	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_ack
	MOVWF	r0x0a
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	BRA	_00165_DS_
_00148_DS_:
;	.line	107; src/app.c	hmv_decode_servo_power(req, &on);
	MOVLW	0x80
; #	MOVWF	r0x0c
; #	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app_handle_on_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app_handle_on_65536_74)
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_hmv_decode_servo_power
	MOVLW	0x06
	ADDWF	FSR1L, F
;	.line	108; src/app.c	if (on > 1u) {
	MOVLW	0x02
	BANKSEL	_app_handle_on_65536_74
	SUBWF	_app_handle_on_65536_74, W, B
	BNC	_00150_DS_
;	.line	109; src/app.c	return error_reply(req, HMV_ERR_RANGE, reply, cap);
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_error_reply
	MOVWF	r0x0a
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	BRA	_00165_DS_
_00150_DS_:
	BANKSEL	_app_handle_on_65536_74
;	.line	111; src/app.c	if (!on) {
	MOVF	_app_handle_on_65536_74, W, B
	BNZ	_00152_DS_
;	.line	112; src/app.c	app_stop(0);
	MOVLW	0x00
	CLRF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
_00152_DS_:
	BANKSEL	_app_handle_on_65536_74
;	.line	114; src/app.c	app.servo_power = on;
	MOVF	_app_handle_on_65536_74, W, B
	BANKSEL	(_app + 4)
	MOVWF	(_app + 4), B
	BANKSEL	_app_handle_on_65536_74
;	.line	115; src/app.c	board_servo_power(on);
	MOVF	_app_handle_on_65536_74, W, B
	MOVWF	POSTDEC1
	CALL	_board_servo_power
	MOVF	POSTINC1, F
;	.line	116; src/app.c	return hmv_encode_ack(reply, cap, req->seq, req->type);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrget1
; #	MOVWF	r0x0b
; #	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_ack
	MOVWF	r0x0a
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	BRA	_00165_DS_
_00153_DS_:
;	.line	119; src/app.c	hmv_decode_set_timeout(req, &ms);
	MOVLW	0x80
; #	MOVWF	r0x0c
; #	MOVF	r0x0c, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app_handle_ms_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app_handle_ms_65536_74)
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_hmv_decode_set_timeout
	MOVLW	0x06
	ADDWF	FSR1L, F
	BANKSEL	_app_handle_ms_65536_74
;	.line	120; src/app.c	if (ms < HMV_TIMEOUT_MIN_MS || ms > HMV_TIMEOUT_MAX_MS) {
	MOVF	_app_handle_ms_65536_74, W, B
	MOVWF	r0x0a
; removed redundant BANKSEL
	MOVF	(_app_handle_ms_65536_74 + 1), W, B
	MOVWF	r0x0b
	MOVLW	0x00
	SUBWF	r0x0b, W
	BNZ	_00237_DS_
	MOVLW	0x14
	SUBWF	r0x0a, W
_00237_DS_:
	BNC	_00154_DS_
	MOVLW	0xea
	SUBWF	r0x0b, W
	BNZ	_00238_DS_
	MOVLW	0x61
	SUBWF	r0x0a, W
_00238_DS_:
	BNC	_00155_DS_
_00154_DS_:
;	.line	121; src/app.c	return error_reply(req, HMV_ERR_RANGE, reply, cap);
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVLW	0x02
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_error_reply
	MOVWF	r0x0a
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	BRA	_00165_DS_
_00155_DS_:
	BANKSEL	(_app_handle_ms_65536_74 + 1)
;	.line	123; src/app.c	cmdto_set_period(&app.timeout, ms);
	MOVF	(_app_handle_ms_65536_74 + 1), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	_app_handle_ms_65536_74, W, B
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app + 10)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app + 10)
	MOVWF	POSTDEC1
	CALL	_cmdto_set_period
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	124; src/app.c	return hmv_encode_ack(reply, cap, req->seq, req->type);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget1
	MOVWF	r0x0a
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrget1
; #	MOVWF	r0x0b
; #	MOVF	r0x0b, W
	MOVWF	POSTDEC1
	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_ack
	MOVWF	r0x0a
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	BRA	_00165_DS_
_00157_DS_:
	BANKSEL	(_app + 5)
;	.line	127; src/app.c	st.flags = app.flags;
	MOVF	(_app + 5), W, B
	BANKSEL	_app_handle_st_65536_74
	MOVWF	_app_handle_st_65536_74, B
	BANKSEL	(_app + 4)
;	.line	128; src/app.c	if (app.servo_power) {
	MOVF	(_app + 4), W, B
	BZ	_00159_DS_
;	.line	129; src/app.c	st.flags |= HMV_STATUS_SERVO_POWER;
	MOVLW	0x01
	BANKSEL	_app_handle_st_65536_74
	IORWF	_app_handle_st_65536_74, W, B
; #	MOVWF	r0x0a
; #	MOVF	r0x0a, W
	MOVWF	_app_handle_st_65536_74, B
_00159_DS_:
;	.line	131; src/app.c	if (board_usb_configured()) {
	CALL	_board_usb_configured
	MOVWF	r0x0a
	MOVF	r0x0a, W
	BZ	_00161_DS_
;	.line	132; src/app.c	st.flags |= HMV_STATUS_USB_CONFIGURED;
	MOVLW	0x08
	BANKSEL	_app_handle_st_65536_74
	IORWF	_app_handle_st_65536_74, W, B
; #	MOVWF	r0x0a
; #	MOVF	r0x0a, W
	MOVWF	_app_handle_st_65536_74, B
_00161_DS_:
	BANKSEL	(_app + 6)
;	.line	134; src/app.c	st.reset_cause = app.reset_cause;
	MOVF	(_app + 6), W, B
	BANKSEL	(_app_handle_st_65536_74 + 1)
	MOVWF	(_app_handle_st_65536_74 + 1), B
	BANKSEL	(_app + 10)
;	.line	135; src/app.c	st.timeout_ms = app.timeout.period_ms;
	MOVF	(_app + 10), W, B
	BANKSEL	(_app_handle_st_65536_74 + 2)
	MOVWF	(_app_handle_st_65536_74 + 2), B
	BANKSEL	(_app + 11)
	MOVF	(_app + 11), W, B
	BANKSEL	(_app_handle_st_65536_74 + 3)
	MOVWF	(_app_handle_st_65536_74 + 3), B
	BANKSEL	_app
;	.line	136; src/app.c	st.speed_left = app.speed_left;
	MOVF	_app, W, B
	BANKSEL	(_app_handle_st_65536_74 + 4)
	MOVWF	(_app_handle_st_65536_74 + 4), B
	BANKSEL	(_app + 1)
	MOVF	(_app + 1), W, B
	BANKSEL	(_app_handle_st_65536_74 + 5)
	MOVWF	(_app_handle_st_65536_74 + 5), B
	BANKSEL	(_app + 2)
;	.line	137; src/app.c	st.speed_right = app.speed_right;
	MOVF	(_app + 2), W, B
	BANKSEL	(_app_handle_st_65536_74 + 6)
	MOVWF	(_app_handle_st_65536_74 + 6), B
	BANKSEL	(_app + 3)
	MOVF	(_app + 3), W, B
	BANKSEL	(_app_handle_st_65536_74 + 7)
	MOVWF	(_app_handle_st_65536_74 + 7), B
;	.line	138; src/app.c	st.frames_ok = (uint16_t)l->parser.stats.frames_ok;
	MOVF	r0x00, W
	ADDLW	0x18
	MOVWF	r0x0a
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x0b
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x0a, FSR0L
	MOVFF	r0x0b, PRODL
	CALL	__gptrget2
	MOVFF	PRODL, r0x0b
	BANKSEL	(_app_handle_st_65536_74 + 8)
	MOVWF	(_app_handle_st_65536_74 + 8), B
	MOVF	r0x0b, W
; removed redundant BANKSEL
	MOVWF	(_app_handle_st_65536_74 + 9), B
;	.line	139; src/app.c	st.frames_bad = (uint16_t)hmv_parser_errors(&l->parser);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_parser_errors
	MOVWF	r0x0a
	MOVFF	PRODL, r0x0b
	MOVLW	0x03
	ADDWF	FSR1L, F
	MOVF	r0x0a, W
	BANKSEL	(_app_handle_st_65536_74 + 10)
	MOVWF	(_app_handle_st_65536_74 + 10), B
	MOVF	r0x0b, W
; removed redundant BANKSEL
	MOVWF	(_app_handle_st_65536_74 + 11), B
;	.line	140; src/app.c	st.frames_unknown = (uint16_t)l->parser.stats.unknown_type;
	MOVLW	0x18
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVLW	0x0a
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget2
	MOVFF	PRODL, r0x01
	BANKSEL	(_app_handle_st_65536_74 + 12)
	MOVWF	(_app_handle_st_65536_74 + 12), B
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_app_handle_st_65536_74 + 13), B
	BANKSEL	(_app + 8)
;	.line	141; src/app.c	st.timeouts = app.timeouts;
	MOVF	(_app + 8), W, B
	BANKSEL	(_app_handle_st_65536_74 + 14)
	MOVWF	(_app_handle_st_65536_74 + 14), B
	BANKSEL	(_app + 9)
	MOVF	(_app + 9), W, B
	BANKSEL	(_app_handle_st_65536_74 + 15)
	MOVWF	(_app_handle_st_65536_74 + 15), B
;	.line	142; src/app.c	return hmv_encode_status(reply, cap, req->seq, &st);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x00
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x01
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	CALL	__gptrget1
	MOVWF	r0x00
	MOVLW	0x80
; #	MOVWF	r0x0a
; #	MOVF	r0x0a, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app_handle_st_65536_74)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app_handle_st_65536_74)
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_status
	MOVWF	r0x00
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x00, W
	BRA	_00165_DS_
_00162_DS_:
;	.line	145; src/app.c	board_reset_encoders();
	CALL	_board_reset_encoders
;	.line	146; src/app.c	return hmv_encode_ack(reply, cap, req->seq, req->type);
	MOVF	r0x03, W
	ADDLW	0x01
	MOVWF	r0x00
	MOVLW	0x00
	ADDWFC	r0x04, W
	MOVWF	r0x01
	MOVLW	0x00
	ADDWFC	r0x05, W
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	CALL	__gptrget1
	MOVWF	r0x00
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	MOVF	r0x05, W
	CALL	__gptrget1
; #	MOVWF	r0x01
; #	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_ack
	MOVWF	r0x00
	MOVLW	0x06
	ADDWF	FSR1L, F
	MOVF	r0x00, W
	BRA	_00165_DS_
_00163_DS_:
;	.line	149; src/app.c	return error_reply(req, HMV_ERR_BAD_LENGTH, reply, cap);
	MOVF	r0x09, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	CALL	_error_reply
	MOVWF	r0x00
	MOVLW	0x08
	ADDWF	FSR1L, F
	MOVF	r0x00, W
_00165_DS_:
;	.line	151; src/app.c	}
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
S_app__error_reply	code
_error_reply:
;	.line	50; src/app.c	static uint8_t error_reply(const hmv_frame_t *req, uint8_t code, uint8_t *reply, uint8_t cap)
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
	MOVLW	0x07
	MOVFF	PLUSW2, r0x05
	MOVLW	0x08
	MOVFF	PLUSW2, r0x06
	MOVLW	0x09
	MOVFF	PLUSW2, r0x07
;	.line	52; src/app.c	app_stop(HMV_STATUS_ERROR_STOP);
	MOVLW	0x04
	MOVWF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
;	.line	53; src/app.c	return hmv_encode_error(reply, cap, req->seq, code, req->type);
	MOVF	r0x00, W
	ADDLW	0x01
	MOVWF	r0x08
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x09
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x08, FSR0L
	MOVFF	r0x09, PRODL
	CALL	__gptrget1
	MOVWF	r0x08
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrget1
; #	MOVWF	r0x00
; #	MOVF	r0x00, W
	MOVWF	POSTDEC1
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x08, W
	MOVWF	POSTDEC1
	MOVF	r0x07, W
	MOVWF	POSTDEC1
	MOVF	r0x06, W
	MOVWF	POSTDEC1
	MOVF	r0x05, W
	MOVWF	POSTDEC1
	MOVF	r0x04, W
	MOVWF	POSTDEC1
	CALL	_hmv_encode_error
	MOVWF	r0x00
	MOVLW	0x07
	ADDWF	FSR1L, F
	MOVF	r0x00, W
;	.line	54; src/app.c	}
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
S_app__app_link_init	code
_app_link_init:
;	.line	41; src/app.c	void app_link_init(app_link_t *l, uint8_t id)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, POSTDEC1
	MOVFF	r0x05, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	MOVLW	0x04
	MOVFF	PLUSW2, r0x02
	MOVLW	0x05
	MOVFF	PLUSW2, r0x03
;	.line	43; src/app.c	hmv_parser_init(&l->parser);
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_hmv_parser_init
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	44; src/app.c	l->id = id;
	MOVF	r0x00, W
	ADDLW	0x26
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x05
	MOVLW	0x00
	ADDWFC	r0x02, W
	MOVFF	r0x03, POSTDEC1
	MOVFF	r0x04, FSR0L
	MOVFF	r0x05, PRODL
	CALL	__gptrput1
;	.line	45; src/app.c	l->bad_seen = 0;
	MOVF	r0x00, W
	ADDLW	0x27
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	CLRF	POSTDEC1
	CLRF	PRODH
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrput2
;	.line	46; src/app.c	l->unknown_seen = 0;
	MOVF	r0x00, W
	ADDLW	0x29
	MOVWF	r0x03
	MOVLW	0x00
	ADDWFC	r0x01, W
	MOVWF	r0x04
	MOVLW	0x00
	ADDWFC	r0x02, W
	CLRF	POSTDEC1
	CLRF	PRODH
	MOVFF	r0x03, FSR0L
	MOVFF	r0x04, PRODL
	CALL	__gptrput2
;	.line	47; src/app.c	l->idle_ms = 0;
	MOVLW	0x2b
	ADDWF	r0x00, F
	MOVLW	0x00
	ADDWFC	r0x01, F
	ADDWFC	r0x02, F
	CLRF	POSTDEC1
	CLRF	PRODH
	MOVFF	r0x00, FSR0L
	MOVFF	r0x01, PRODL
	MOVF	r0x02, W
	CALL	__gptrput2
;	.line	48; src/app.c	}
	MOVFF	PREINC1, r0x05
	MOVFF	PREINC1, r0x04
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_app__app_init	code
_app_init:
;	.line	27; src/app.c	void app_init(uint8_t reset_cause, uint8_t transports)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	MOVLW	0x03
	MOVFF	PLUSW2, r0x01
	BANKSEL	(_app + 4)
;	.line	29; src/app.c	app.servo_power = 0;
	CLRF	(_app + 4), B
; removed redundant BANKSEL
;	.line	30; src/app.c	app.flags = 0;
	CLRF	(_app + 5), B
;	.line	31; src/app.c	app.reset_cause = reset_cause;
	MOVF	r0x00, W
; removed redundant BANKSEL
	MOVWF	(_app + 6), B
;	.line	32; src/app.c	app.transports = transports;
	MOVF	r0x01, W
; removed redundant BANKSEL
	MOVWF	(_app + 7), B
; removed redundant BANKSEL
;	.line	33; src/app.c	app.timeouts = 0;
	CLRF	(_app + 8), B
; removed redundant BANKSEL
	CLRF	(_app + 9), B
;	.line	34; src/app.c	cmdto_init(&app.timeout, HMV_TIMEOUT_DEFAULT_MS);
	MOVLW	0x01
	MOVWF	POSTDEC1
	MOVLW	0xf4
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app + 10)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app + 10)
	MOVWF	POSTDEC1
	CALL	_cmdto_init
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	35; src/app.c	enc_init(&enc_left);
	MOVLW	0x80
; #	MOVWF	r0x02
; #	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_enc_left)
	MOVWF	POSTDEC1
	MOVLW	LOW(_enc_left)
	MOVWF	POSTDEC1
	CALL	_enc_init
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	36; src/app.c	enc_init(&enc_right);
	MOVLW	0x80
; #	MOVWF	r0x02
; #	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_enc_right)
	MOVWF	POSTDEC1
	MOVLW	LOW(_enc_right)
	MOVWF	POSTDEC1
	CALL	_enc_init
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	37; src/app.c	board_servo_power(0);
	MOVLW	0x00
	CLRF	POSTDEC1
	CALL	_board_servo_power
	MOVF	POSTINC1, F
;	.line	38; src/app.c	app_stop(0);
	MOVLW	0x00
	CLRF	POSTDEC1
	CALL	_app_stop
	MOVF	POSTINC1, F
;	.line	39; src/app.c	}
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_app__app_stop	code
_app_stop:
;	.line	18; src/app.c	void app_stop(uint8_t reason)
	MOVFF	FSR2L, POSTDEC1
	MOVFF	FSR1L, FSR2L
	MOVFF	r0x00, POSTDEC1
	MOVLW	0x02
	MOVFF	PLUSW2, r0x00
	BANKSEL	_app
;	.line	20; src/app.c	app.speed_left = 0;
	CLRF	_app, B
; removed redundant BANKSEL
	CLRF	(_app + 1), B
; removed redundant BANKSEL
;	.line	21; src/app.c	app.speed_right = 0;
	CLRF	(_app + 2), B
; removed redundant BANKSEL
	CLRF	(_app + 3), B
; removed redundant BANKSEL
;	.line	22; src/app.c	app.flags |= reason;
	MOVF	(_app + 5), W, B
	IORWF	r0x00, F
	MOVF	r0x00, W
; removed redundant BANKSEL
	MOVWF	(_app + 5), B
;	.line	23; src/app.c	cmdto_disarm(&app.timeout);
	MOVLW	0x80
; #	MOVWF	r0x02
; #	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVLW	HIGH(_app + 10)
	MOVWF	POSTDEC1
	MOVLW	LOW(_app + 10)
	MOVWF	POSTDEC1
	CALL	_cmdto_disarm
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	24; src/app.c	apply_speeds();
	CALL	_apply_speeds
;	.line	25; src/app.c	}
	MOVFF	PREINC1, r0x00
	MOVFF	PREINC1, FSR2L
	RETURN	

; ; Starting pCode block
S_app__apply_speeds	code
_apply_speeds:
;	.line	10; src/app.c	static void apply_speeds(void)
	MOVFF	r0x00, POSTDEC1
	MOVFF	r0x01, POSTDEC1
	MOVFF	r0x02, POSTDEC1
	MOVFF	r0x03, POSTDEC1
	BANKSEL	(_app + 1)
;	.line	12; src/app.c	enc_set_direction(&enc_left, app.speed_left);
	MOVF	(_app + 1), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	_app, W, B
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_enc_left)
	MOVWF	POSTDEC1
	MOVLW	LOW(_enc_left)
	MOVWF	POSTDEC1
	CALL	_enc_set_direction
	MOVLW	0x05
	ADDWF	FSR1L, F
	BANKSEL	(_app + 3)
;	.line	13; src/app.c	enc_set_direction(&enc_right, app.speed_right);
	MOVF	(_app + 3), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	(_app + 2), W, B
	MOVWF	POSTDEC1
	MOVLW	0x80
	MOVWF	POSTDEC1
	MOVLW	HIGH(_enc_right)
	MOVWF	POSTDEC1
	MOVLW	LOW(_enc_right)
	MOVWF	POSTDEC1
	CALL	_enc_set_direction
	MOVLW	0x05
	ADDWF	FSR1L, F
;	.line	14; src/app.c	board_set_pulses_us(servo_pulse_us(app.speed_left, SERVO_LEFT_REVERSED),
	CLRF	POSTDEC1
	BANKSEL	(_app + 1)
	MOVF	(_app + 1), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	_app, W, B
	MOVWF	POSTDEC1
	CALL	_servo_pulse_us
	MOVWF	r0x00
	MOVFF	PRODL, r0x01
	MOVLW	0x03
	ADDWF	FSR1L, F
;	.line	15; src/app.c	servo_pulse_us(app.speed_right, SERVO_RIGHT_REVERSED));
	MOVLW	0x01
	MOVWF	POSTDEC1
	BANKSEL	(_app + 3)
	MOVF	(_app + 3), W, B
	MOVWF	POSTDEC1
; removed redundant BANKSEL
	MOVF	(_app + 2), W, B
	MOVWF	POSTDEC1
	CALL	_servo_pulse_us
	MOVWF	r0x02
	MOVFF	PRODL, r0x03
	MOVLW	0x03
	ADDWF	FSR1L, F
	MOVF	r0x03, W
	MOVWF	POSTDEC1
	MOVF	r0x02, W
	MOVWF	POSTDEC1
	MOVF	r0x01, W
	MOVWF	POSTDEC1
	MOVF	r0x00, W
	MOVWF	POSTDEC1
	CALL	_board_set_pulses_us
	MOVLW	0x04
	ADDWF	FSR1L, F
;	.line	16; src/app.c	}
	MOVFF	PREINC1, r0x03
	MOVFF	PREINC1, r0x02
	MOVFF	PREINC1, r0x01
	MOVFF	PREINC1, r0x00
	RETURN	



; Statistics:
; code size:	 4098 (0x1002) bytes ( 3.13%)
;           	 2049 (0x0801) words
; udata size:	   95 (0x005f) bytes ( 5.30%)
; access size:	   16 (0x0010) bytes


	end
