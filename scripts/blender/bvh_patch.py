# Debian's Blender 3.4 BVH importer opens files with mode 'rU', which Python 3.11 refuses.
# Patch the importer module's `open` in memory (nothing installed is changed).
import builtins


def patch_bvh_importer():
    from io_anim_bvh import import_bvh

    def open_without_u(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

    import_bvh.open = open_without_u
