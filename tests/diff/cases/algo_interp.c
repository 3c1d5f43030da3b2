/* A tiny expression interpreter: tokenizer, recursive-descent parser to bytecode,
   stack VM with variables and loops (while/if), running small programs. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

enum { PUSH, LOAD, STORE, ADD, SUB, MUL, DIV, MOD, LT, EQ, JZ, JMP, PRINT, HALT };
static int code[1024], nc, vars[26];
static const char *p;

static void skip(void) { while (isspace((unsigned char)*p)) p++; }
static int accept(const char *s) { skip(); size_t n = strlen(s); if (!strncmp(p, s, n)) { p += n; return 1; } return 0; }
static void emit(int x) { code[nc++] = x; }
static void expr(void);
static void primary(void) {
  skip();
  if (isdigit((unsigned char)*p)) { int v = 0; while (isdigit((unsigned char)*p)) v = v * 10 + *p++ - '0'; emit(PUSH); emit(v); }
  else if (islower((unsigned char)*p)) { emit(LOAD); emit(*p++ - 'a'); }
  else if (accept("(")) { expr(); accept(")"); }
}
static void term(void) { primary(); for (;;) { if (accept("*")) primary(), emit(MUL); else if (accept("/")) primary(), emit(DIV); else if (accept("%")) primary(), emit(MOD); else return; } }
static void arith(void) { term(); for (;;) { if (accept("+")) term(), emit(ADD); else if (accept("-")) term(), emit(SUB); else return; } }
static void expr(void) { arith(); if (accept("<")) arith(), emit(LT); else if (accept("==")) arith(), emit(EQ); }
static void stmt(void);
static void block(void) { accept("{"); while (!accept("}")) stmt(); }
static void stmt(void) {
  if (accept("while")) { int top = nc; expr(); emit(JZ); int fix = nc; emit(0); block(); emit(JMP); emit(top); code[fix] = nc; }
  else if (accept("if")) { expr(); emit(JZ); int fix = nc; emit(0); block(); code[fix] = nc; }
  else if (accept("print")) { expr(); emit(PRINT); accept(";"); }
  else { skip(); int v = *p++ - 'a'; accept("="); expr(); emit(STORE); emit(v); accept(";"); }
}
static long run(void) {
  int st[64], sp = 0, pc = 0;
  long steps = 0;
  for (;;) {
    steps++;
    switch (code[pc++]) {
      case PUSH: st[sp++] = code[pc++]; break;
      case LOAD: st[sp++] = vars[code[pc++]]; break;
      case STORE: vars[code[pc++]] = st[--sp]; break;
      case ADD: sp--; st[sp - 1] += st[sp]; break;
      case SUB: sp--; st[sp - 1] -= st[sp]; break;
      case MUL: sp--; st[sp - 1] *= st[sp]; break;
      case DIV: sp--; st[sp - 1] = st[sp] ? st[sp - 1] / st[sp] : 0; break;
      case MOD: sp--; st[sp - 1] = st[sp] ? st[sp - 1] % st[sp] : 0; break;
      case LT: sp--; st[sp - 1] = st[sp - 1] < st[sp]; break;
      case EQ: sp--; st[sp - 1] = st[sp - 1] == st[sp]; break;
      case JZ: if (!st[--sp]) pc = code[pc]; else pc++; break;
      case JMP: pc = code[pc]; break;
      case PRINT: printf("%d\n", st[--sp]); break;
      case HALT: return steps;
    }
  }
}
static void compile_run(const char *src) {
  nc = 0;
  memset(vars, 0, sizeof vars);
  p = src;
  skip();
  while (*p) { stmt(); skip(); }
  emit(HALT);
  long steps = run();
  printf("-- %d words, %ld steps\n", nc, steps);
}

int main(void) {
  compile_run("a = 1; b = 1; n = 0; while n < 20 { print a; c = a + b; a = b; b = c; n = n + 1; }");
  compile_run("n = 2; c = 0; while n < 300 { d = 2; p = 1; while d * d < n + 1 { if n % d == 0 { p = 0; } d = d + 1; } if p { c = c + 1; } n = n + 1; } print c;");
  compile_run("x = 27; s = 0; while 1 < x { if x % 2 == 0 { x = x / 2; } if x % 2 == 1 { if 1 < x { x = 3 * x + 1; } } s = s + 1; } print s;");
  compile_run("print (3 + 4) * (10 - 2) / 3 % 7;");
  return 0;
}
