#!/usr/bin/env bash
# Fails (exit 1) if a firmware ELF links any heap entry point. This is what makes "no heap" a
# build property rather than a promise: the image target runs it before the image exists.
set -euo pipefail
elf=${1:?usage: check_no_heap.sh IMAGE.elf}
nm=${NM:-arm-none-eabi-nm}

forbidden='^(malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|__cxa_allocate_exception|operator new.*|operator delete.*)$'
# nm -C prints "ADDR T name(args)" for defined and "U name(args)" for undefined symbols.
hits=$("$nm" -C "$elf" | sed -E 's/^[0-9a-fA-F]* *[A-Za-z] //; s/\(.*$//' | grep -E "$forbidden" | sort -u || true)
if [ -n "$hits" ]; then
  while IFS= read -r s; do echo "heap check: forbidden symbol '$s' in $elf" >&2; done <<< "$hits"
  exit 1
fi
echo "heap check: $(basename "$elf") links no malloc/free/new/delete/_sbrk"
