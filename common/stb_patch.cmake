# cg_stb_patched_copy(HEADER OUT_DIR FOUND_VAR): writes OUT_DIR/stb/stb_image.h, a copy of HEADER
# with the three JPEG Huffman edits described in common/CMakeLists.txt, and sets FOUND_VAR to
# TRUE; when any edited line is missing from HEADER (another stb version) it writes nothing and
# sets FOUND_VAR to FALSE. Shared by the project's build and the WebAssembly module's (web/wasm).
function(cg_stb_patched_copy header out_dir found_var)
  file(READ "${header}" stb_image_text)
  set(stb_edits_found TRUE)
  # stb_edit(FIND REPLACE): replaces the one line FIND of the header's text with REPLACE.
  macro(stb_edit find replace)
    string(FIND "${stb_image_text}" "${find}" at)
    if(at EQUAL -1)
      set(stb_edits_found FALSE)
    else()
      string(REPLACE "${find}" "${replace}" stb_image_text "${stb_image_text}")
    endif()
  endmacro()
  stb_edit("   h->size[k] = 0;\n"
    "   memset(h->size + k, 0, sizeof(h->size) - k); /* unused entries zeroed (cg build) */\n")
  stb_edit("   for (k=FAST_BITS+1 ; ; ++k)\n"
    "   for (k=FAST_BITS+1 ; k < 17; ++k) /* stops at the last length (cg build) */\n")
  set(stb_huffman_assert
    "   STBI_ASSERT((((j->code_buffer) >> (32 - h->size[c])) & stbi__bmask[h->size[c]]) == h->code[c]);\n")
  stb_edit("${stb_huffman_assert}"
    "   if (c < 0 || c >= 256 || h->size[c] != k) return -1; /* no symbol of this length (cg build) */\n${stb_huffman_assert}")
  if(stb_edits_found)
    file(WRITE "${out_dir}/stb/stb_image.h.new" "${stb_image_text}")
    file(COPY_FILE "${out_dir}/stb/stb_image.h.new" "${out_dir}/stb/stb_image.h" ONLY_IF_DIFFERENT)
  endif()
  set(${found_var} ${stb_edits_found} PARENT_SCOPE)
endfunction()
