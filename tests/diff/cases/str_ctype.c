/* ctype classification and case mapping over 0..255 (EOF too). */
#include <ctype.h>
#include <stdio.h>

int main(void) {
  for (int c = -1; c < 256; c += 1) {
    unsigned m = (isalpha(c) ? 1 : 0) | (isdigit(c) ? 2 : 0) | (isspace(c) ? 4 : 0) |
                 (ispunct(c) ? 8 : 0) | (isupper(c) ? 16 : 0) | (islower(c) ? 32 : 0) |
                 (isxdigit(c) ? 64 : 0) | (isprint(c) ? 128 : 0) | (iscntrl(c) ? 256 : 0);
    if (c < 128 || (c & 15) == 0) printf("%d:%x:%d:%d ", c, m, toupper(c), tolower(c));
    if ((c & 7) == 7) printf("\n");
  }
  printf("\n");
  return 0;
}
