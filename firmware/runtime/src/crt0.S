/* Reset entry of the firmware runtime (docs/firmware.md "Boot sequence").
 *
 * The core leaves reset in supervisor mode at the reset event level
 * (IPEND = RST | global disable), with the stack and the cycle counter
 * undefined. This code, in L1 instruction SRAM because SDRAM is not yet
 * set up:
 *   1. sets the stack (top of L1 data bank B), FP, the circular-buffer
 *      lengths (the C ABI assumes L0-L3 = 0) and the loop counters,
 *      and turns CYCLES on (SYSCFG.CCEN);
 *   2. calls rt_reset_init (boot.c, L1): event vector table, PLL with the
 *      relock sequence, SDRAM controller, CPLBs and caches;
 *   3. clears .bss (SDRAM) and .l1.bss;
 *   4. leaves the reset level for IVG15 as Blackfin start-up code does:
 *      IMASK with IVG15 (and IVHW), RAISE 15, RETI = a wait loop, RTI; the
 *      pending IVG15 is taken at once, in supervisor mode;
 *   5. at IVG15 pushes RETI (re-enables interrupts at this level) and calls
 *      rt_main (startup.c): console, argc/argv from the command line R0
 *      pointed at on entry (saved first of all), then exit(main()).
 * .data needs no copy: loaders put every section at its run address. */
	.section .text.start, "ax", @progbits
	.global __start
	.type __start, STT_FUNC
__start:
	/* R0: the command line a loader left (one string in scratch SRAM, as
	 * the platform's ELF loading passes it); startup.c checks it. .l1.data
	 * is loaded, not cleared. */
	P0.L = ___rt_boot_r0;
	P0.H = ___rt_boot_r0;
	[P0] = R0;
	SP.L = __stack_top;
	SP.H = __stack_top;
	USP = SP;
	FP = 0;
	L0 = 0; L1 = 0; L2 = 0; L3 = 0;
	R0 = 0;
	LC0 = R0;
	LC1 = R0;
	R0 = SYSCFG;
	BITSET (R0, 1);                /* CCEN */
	SYSCFG = R0;
	CSYNC;

	SP += -12;                     /* the callee's argument save area */
	CALL _rt_reset_init;
	SP += 12;

	R0 = 0;
	P0.L = __bss_start;
	P0.H = __bss_start;
	P1.L = __bss_end;
	P1.H = __bss_end;
1:	CC = P0 < P1 (IU);
	IF !CC JUMP 2f;
	[P0++] = R0;
	JUMP 1b;
2:	P0.L = __l1_bss_start;
	P0.H = __l1_bss_start;
	P1.L = __l1_bss_end;
	P1.H = __l1_bss_end;
3:	CC = P0 < P1 (IU);
	IF !CC JUMP 4f;
	[P0++] = R0;
	JUMP 3b;
4:
	/* IMASK: IVHW (bit 5) and IVG15 (bit 15); the unmaskable levels are
	 * always on. */
	R0 = 0x8020 (Z);
	STI R0;
	RAISE 15;
	P0.L = 5f;
	P0.H = 5f;
	RETI = P0;
	RTI;
5:	JUMP 5b;                       /* user mode until IVG15 is taken */
	.size __start, .-__start

	.global __rt_ivg15_entry
	.type __rt_ivg15_entry, STT_FUNC
__rt_ivg15_entry:
	[--SP] = RETI;                 /* clears the global disable: nesting on */
	SP += -12;
	P0.L = _rt_main;               /* in SDRAM: beyond CALL's +-16 MB */
	P0.H = _rt_main;
	CALL (P0);
6:	IDLE;                          /* rt_main does not return */
	JUMP 6b;
	.size __rt_ivg15_entry, .-__rt_ivg15_entry

/* Marks the image as built on this runtime: `orgsim run` then runs it as
 * bare-metal firmware (operating environment) rather than as a -msim
 * program whose system calls the host serves. The value is the runtime's
 * interface version. */
	.section .rodata.orgsim_runtime, "a", @progbits
	.align 4
	.global _orgsim_runtime_version
	.type _orgsim_runtime_version, STT_OBJECT
_orgsim_runtime_version:
	.long 1
	.size _orgsim_runtime_version, 4
