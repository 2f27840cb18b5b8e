// Loads the native library from an unpacked package tarball on Mono (LD_LIBRARY_PATH names only
// the package's Runtime/Plugins/Linux/x86_64) and proves it: the ABI check at first use passes,
// a built-in preset generates a mesh, and /proc/self/maps shows libripe.so mapped from the package.
using System;
using System.IO;
using Ripe;

static class LoadFromPackage
{
    static int Main(string[] args)
    {
        string pluginDir = Path.GetFullPath(args[0]);
        RipeLibrary.EnsureReady();
        string id = Preset.BuiltinIds()[0];
        using (Preset p = Preset.Builtin(id))
        using (ProduceMesh m = ProduceMesh.Generate(p, 1, 0.5f, 0))
        {
            if (m.VertexCount <= 0) { Console.WriteLine("package: the mesh is empty"); return 1; }
            Console.WriteLine("package: library " + RipeLibrary.Version + " (ABI " + RipeLibrary.AbiVersion + "), " + id + " has " + m.VertexCount + " vertices");
        }
        foreach (string line in File.ReadAllLines("/proc/self/maps"))
        {
            if (!line.EndsWith("libripe.so", StringComparison.Ordinal)) continue;
            string path = line.Substring(line.IndexOf('/'));
            bool inside = path.StartsWith(pluginDir + "/", StringComparison.Ordinal);
            Console.WriteLine("package: libripe.so mapped from " + path + (inside ? " (inside the unpacked package)" : " (NOT the package's)"));
            return inside ? 0 : 1;
        }
        Console.WriteLine("package: libripe.so is not mapped");
        return 1;
    }
}
