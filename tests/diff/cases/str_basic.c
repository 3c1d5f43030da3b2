/* string.h: strlen strcpy strcat strcmp strncmp strchr strrchr strstr strspn strtok. */
#include <stdio.h>
#include <string.h>

int main(void) {
  char buf[128];
  strcpy(buf, "Hello");
  strcat(buf, ", ");
  strncat(buf, "Blackfin world!!!", 14);
  printf("[%s] len=%u\n", buf, (unsigned)strlen(buf));
  printf("cmp %d %d %d %d\n", strcmp("abc", "abd") < 0, strcmp("b", "a") > 0, strcmp("x", "x"),
         strncmp("abcdef", "abcxyz", 3));
  printf("chr [%s] rchr [%s] str [%s]\n", strchr(buf, 'o'), strrchr(buf, 'o'),
         strstr(buf, "fin"));
  printf("spn %u cspn %u pbrk [%s]\n", (unsigned)strspn("aabbcdd", "ab"),
         (unsigned)strcspn("hello, world", ",;"), strpbrk("key=value", "=:"));
  char text[] = "  alpha beta,gamma;;delta  epsilon ";
  int n = 0;
  for (char *t = strtok(text, " ,;"); t; t = strtok(NULL, " ,;")) printf("tok%d [%s]\n", n++, t);
  char *d = strdup("duplicate me");
  printf("dup [%s]\n", d);
  printf("ncpy [%.*s]\n", 4, strncpy(buf, "abcdefgh", 10));
  printf("casecmp %d\n", strcasecmp("HeLLo", "hello"));
  return 0;
}
