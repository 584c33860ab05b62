# GENERATED FILE - DO NOT EDIT (snmotion codegen).
# Build the generated solvers as they are: one static library per n.
#   make            -> libsnm_n3.a ... libsnm_n6.a
#   make CC=clang CFLAGS='-O3 -march=native'
# Each solver is one .c and one .h, C99, libm only; compile it into your own
# build instead if you prefer (cc -std=c99 -O2 -c snm_n3.c).
CC     ?= cc
CFLAGS ?= -O2
NS     := 3 4 5 6

all: $(foreach n,$(NS),libsnm_n$(n).a)

libsnm_n%.a: snm_n%.o
	$(AR) rcs $@ $<

snm_n%.o: snm_n%.c snm_n%.h
	$(CC) -std=c99 $(CFLAGS) -c $< -o $@

clean:
	rm -f *.o *.a

.PHONY: all clean
