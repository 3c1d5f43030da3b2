/* String manipulation: reverse, palindrome check, word counting, caesar cipher, itoa. */
#include <stdio.h>
#include <string.h>

static void reverse(char *s) {
  for (size_t i = 0, j = strlen(s); i + 1 < j; i++, j--) {
    char t = s[i];
    s[i] = s[j - 1];
    s[j - 1] = t;
  }
}

static int palin(const char *s) {
  size_t i = 0, j = strlen(s);
  while (i < j) {
    while (i < j && s[i] == ' ') i++;
    while (i < j && s[j - 1] == ' ') j--;
    if (i < j && s[i] != s[j - 1]) return 0;
    i++, j--;
  }
  return 1;
}

static char *itoa_base(long v, char *out, int base) {
  char tmp[40];
  int n = 0, neg = v < 0;
  unsigned long u = neg ? -(unsigned long)v : (unsigned long)v;
  do tmp[n++] = "0123456789abcdefghijklmnopqrstuvwxyz"[u % base]; while (u /= base);
  char *p = out;
  if (neg) *p++ = '-';
  while (n) *p++ = tmp[--n];
  *p = 0;
  return out;
}

int main(void) {
  char s[] = "The quick brown fox jumps over the lazy dog";
  reverse(s);
  printf("%s\n", s);
  const char *ps[] = {"racecar", "a man a plan", "never odd or even", "x", "", "ab"};
  for (int i = 0; i < 6; i++) printf("'%s' %d\n", ps[i], palin(ps[i]));
  char c[] = "Attack at Dawn! 123";
  for (char *p = c; *p; p++) {
    if (*p >= 'a' && *p <= 'z') *p = (char)('a' + (*p - 'a' + 13) % 26);
    if (*p >= 'A' && *p <= 'Z') *p = (char)('A' + (*p - 'A' + 13) % 26);
  }
  printf("rot13 %s\n", c);
  char b2[40], b16[40], b36[40];
  long vals[] = {0, 255, -255, 2147483647, -2147483647 - 1, 1295};
  for (int i = 0; i < 6; i++)
    printf("%s %s %s\n", itoa_base(vals[i], b2, 2), itoa_base(vals[i], b16, 16),
           itoa_base(vals[i], b36, 36));
  return 0;
}
