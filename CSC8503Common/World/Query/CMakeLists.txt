# The world query: the acceleration structure over the objects (WorldBVH, WorldBounds), the
# collectors, and the query compiled once per instruction set, the path chosen at run time
# (RayQueryPath.h). Part of CSC8503World.
target_sources(CSC8503World PRIVATE
    RayQueryPath.cpp
    WorldBounds.cpp
    WorldBVH.cpp
    WorldBVHQuery.cpp
)
target_include_directories(CSC8503World PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# ncl_add_query_path(<Name> LANES <4|8> [TARGET <instruction sets>] [MASK_REGISTERS])
# Adds the path <Name> to CSC8503World (ncl_add_path_unit, Collision/CMakeLists.txt): a generated
# translation unit QueryPath<Name>.cpp that compiles QueryPathUnit.inl in namespace
# WorldQuery<Name> into the table <Name>Path (QueryPathTable.h).
function(ncl_add_query_path name)
    ncl_add_path_unit(CSC8503World UNIT QueryPath${name}.cpp INCLUDE QueryPathUnit.inl
        MACROS NCL_QUERY_PATH NAMESPACE WorldQuery${name} TABLE ${name}Path ${ARGN})
endfunction()

ncl_add_query_path(Baseline LANES 4)
ncl_add_query_path(AVX2 LANES 8 TARGET "avx2")
ncl_add_query_path(AVX512 LANES 8 TARGET "avx2,avx512f,avx512vl,avx512bw,avx512dq" MASK_REGISTERS)
