// Package coherence: what Unity needs to import com.ripe.produce as a package, checked on the files.
// - one version: package.json, the top released entry of CHANGELOG.md (Keep a Changelog) and the
//   version constant in code (Ripe.PackageInfo.Version or Ripe.RipeLibrary.PackageVersion, read
//   from the compiled runtime) agree;
// - every asmdef is there, editor-only assemblies are editor-only, test assemblies are gated by
//   UNITY_INCLUDE_TESTS, and every reference names an assembly that exists;
// - every file and folder outside `~` folders has a .meta, each with a unique 32-hex GUID, and no
//   .meta is left without its asset (native plug-ins and their .meta files are written together by
//   Tools~/build-native.sh and Tools~/pack.py, never committed).
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace Ripe.Tests.Package
{
    [TestFixture]
    public class PackageCoherenceTests
    {
        static string Root
        {
            get
            {
                string root = Environment.GetEnvironmentVariable("RIPE_PACKAGE");
                Assert.IsFalse(string.IsNullOrEmpty(root), "RIPE_PACKAGE must name the package folder");
                Assert.IsTrue(Directory.Exists(root), "package folder " + root + " does not exist");
                return root;
            }
        }

        static string Rel(string path)
        {
            return path.Substring(Root.Length).TrimStart('/').Replace('\\', '/');
        }

        static string JsonString(string json, string key)
        {
            var m = Regex.Match(json, "\"" + Regex.Escape(key) + "\"\\s*:\\s*\"((?:[^\"\\\\]|\\\\.)*)\"");
            return m.Success ? m.Groups[1].Value : null;
        }

        static List<string> JsonStrings(string json, string key)
        {
            var m = Regex.Match(json, "\"" + Regex.Escape(key) + "\"\\s*:\\s*\\[([^\\]]*)\\]");
            var list = new List<string>();
            if (!m.Success) return list;
            foreach (Match s in Regex.Matches(m.Groups[1].Value, "\"((?:[^\"\\\\]|\\\\.)*)\"")) list.Add(s.Groups[1].Value);
            return list;
        }

        [Test]
        public void PackageJsonNamesThePackage()
        {
            string json = File.ReadAllText(Path.Combine(Root, "package.json"));
            Assert.AreEqual("com.ripe.produce", JsonString(json, "name"));
            StringAssert.IsMatch(@"^\d+\.\d+\.\d+(-[0-9A-Za-z.-]+)?$", JsonString(json, "version") ?? "", "version is SemVer");
            Assert.AreEqual("2021.3", JsonString(json, "unity"));
            Assert.IsNotNull(JsonString(json, "displayName"), "displayName");
            // Every sample the manifest lists exists.
            foreach (Match m in Regex.Matches(json, "\"path\"\\s*:\\s*\"([^\"]+)\""))
                Assert.IsTrue(Directory.Exists(Path.Combine(Root, m.Groups[1].Value)), "sample path " + m.Groups[1].Value + " is missing");
        }

        [Test]
        public void VersionsAgree()
        {
            string json = File.ReadAllText(Path.Combine(Root, "package.json"));
            string manifest = JsonString(json, "version");
            Assert.IsNotNull(manifest, "package.json has no version");

            // The top released entry: "## [1.2.3] - 2026-12-14" (an [Unreleased] section may come first).
            string changelog = null;
            foreach (var line in File.ReadAllLines(Path.Combine(Root, "CHANGELOG.md")))
            {
                var m = Regex.Match(line, @"^##\s*\[([^\]]+)\]");
                if (!m.Success || m.Groups[1].Value.Equals("Unreleased", StringComparison.OrdinalIgnoreCase)) continue;
                changelog = m.Groups[1].Value;
                break;
            }
            Assert.AreEqual(manifest, changelog, "CHANGELOG.md's top released entry must be package.json's version");

            string code = CodeVersion();
            if (code != null) Assert.AreEqual(manifest, code, "the version constant in code must be package.json's version");
            else Console.WriteLine("note: the runtime has no version constant (Ripe.PackageInfo.Version or Ripe.RipeLibrary.PackageVersion); package.json and CHANGELOG.md agree");
        }

        // Where the runtime keeps the package version in code: (type, constant). The first found counts.
        static readonly string[][] VersionConstants =
        {
            new[] { "Ripe.PackageInfo", "Version" },
            new[] { "Ripe.RipeLibrary", "PackageVersion" },
        };

        // The package version constant from the compiled runtime (or its sources), null when none.
        static string CodeVersion()
        {
            string dll = Environment.GetEnvironmentVariable("RIPE_RUNTIME_DLL");
            if (!string.IsNullOrEmpty(dll))
            {
                var assembly = Assembly.LoadFrom(dll);
                foreach (var c in VersionConstants)
                {
                    var type = assembly.GetType(c[0]);
                    if (type == null) continue;
                    var field = type.GetField(c[1], BindingFlags.Public | BindingFlags.Static);
                    Assert.IsNotNull(field, c[0] + " has no public constant " + c[1]);
                    Assert.IsTrue(field.IsLiteral, c[0] + "." + c[1] + " must be a const");
                    return (string)field.GetRawConstantValue();
                }
                return null;
            }
            // No compiled runtime: read the constant from the sources.
            foreach (var file in Directory.GetFiles(Path.Combine(Root, "Runtime"), "*.cs", SearchOption.AllDirectories))
            {
                string text = File.ReadAllText(file);
                foreach (var c in VersionConstants)
                {
                    string cls = c[0].Substring(c[0].LastIndexOf('.') + 1);
                    var m = Regex.Match(text, @"class\s+" + cls + @"\b[\s\S]*?const\s+string\s+" + c[1] + @"\s*=\s*""([^""]+)""");
                    if (m.Success) return m.Groups[1].Value;
                }
            }
            return null;
        }

        [Test]
        public void AssemblyDefinitionsAreCompleteAndConsistent()
        {
            var asmdefs = Directory.GetFiles(Root, "*.asmdef", SearchOption.AllDirectories)
                .Where(p => !InTildeFolder(Rel(p))).ToList();
            var byFolder = asmdefs.ToDictionary(p => Path.GetDirectoryName(Rel(p)).Replace('\\', '/'), p => File.ReadAllText(p));
            foreach (var folder in new[] { "Runtime", "Editor", "Tests/Editor" })
                Assert.IsTrue(byFolder.ContainsKey(folder), folder + " has no asmdef");
            if (Directory.Exists(Path.Combine(Root, "Tests/Runtime")))
                Assert.IsTrue(byFolder.ContainsKey("Tests/Runtime"), "Tests/Runtime has no asmdef");

            var names = new HashSet<string>();
            foreach (var kv in byFolder)
            {
                string name = JsonString(kv.Value, "name");
                Assert.IsNotNull(name, kv.Key + ": asmdef has no name");
                Assert.IsTrue(names.Add(name), "two asmdefs are named " + name);
            }
            foreach (var kv in byFolder)
            {
                var platforms = JsonStrings(kv.Value, "includePlatforms");
                var constraints = JsonStrings(kv.Value, "defineConstraints");
                if (kv.Key.StartsWith("Editor", StringComparison.Ordinal) || kv.Key == "Tests/Editor")
                    CollectionAssert.AreEqual(new[] { "Editor" }, platforms, kv.Key + ": editor assemblies are editor-only");
                else
                    CollectionAssert.DoesNotContain(platforms, "Editor", kv.Key + ": runtime assemblies are not editor-only");
                if (kv.Key.StartsWith("Tests", StringComparison.Ordinal))
                    CollectionAssert.Contains(constraints, "UNITY_INCLUDE_TESTS", kv.Key + ": tests are gated by UNITY_INCLUDE_TESTS");
                foreach (var r in JsonStrings(kv.Value, "references"))
                {
                    bool known = names.Contains(r) || r.StartsWith("Unity", StringComparison.Ordinal) || r.StartsWith("GUID:", StringComparison.Ordinal);
                    Assert.IsTrue(known, kv.Key + ": reference " + r + " names no assembly");
                }
            }
            StringAssert.Contains("Ripe.Runtime", byFolder["Editor"], "the editor assembly references the runtime");
        }

        [Test]
        public void EveryAssetHasAMetaWithAUniqueGuid()
        {
            var missing = new List<string>();
            var guids = new Dictionary<string, string>();
            var problems = new List<string>();
            foreach (var path in Entries(Root))
            {
                string rel = Rel(path);
                if (rel.EndsWith(".meta", StringComparison.Ordinal))
                {
                    string asset = path.Substring(0, path.Length - 5);
                    if (!File.Exists(asset) && !Directory.Exists(asset))
                        problems.Add(rel + " has no asset");
                    var m = Regex.Match(File.ReadAllText(path), @"(?m)^guid:\s*([0-9a-f]{32})\s*$");
                    if (!m.Success)
                    {
                        problems.Add(rel + " has no 32-hex guid line");
                        continue;
                    }
                    string other;
                    if (guids.TryGetValue(m.Groups[1].Value, out other)) problems.Add(rel + " repeats the GUID of " + other);
                    else guids.Add(m.Groups[1].Value, rel);
                    continue;
                }
                if (!File.Exists(path + ".meta")) missing.Add(rel);
            }
            Assert.IsEmpty(missing, "assets without .meta: " + string.Join(", ", missing.ToArray()));
            Assert.IsEmpty(problems, string.Join("\n", problems.ToArray()));
            Assert.Greater(guids.Count, 10, "the package has its .meta files");
        }

        // Files and folders Unity imports: everything except hidden entries and `~` folders' content.
        static IEnumerable<string> Entries(string dir)
        {
            foreach (var e in Directory.GetFileSystemEntries(dir).OrderBy(x => x, StringComparer.Ordinal))
            {
                string name = Path.GetFileName(e);
                if (name.StartsWith(".", StringComparison.Ordinal)) continue;
                if (Directory.Exists(e))
                {
                    if (name.EndsWith("~", StringComparison.Ordinal)) continue;
                    yield return e;
                    foreach (var sub in Entries(e)) yield return sub;
                }
                else
                {
                    yield return e;
                }
            }
        }

        static bool InTildeFolder(string rel)
        {
            return rel.Split('/').Any(part => part.EndsWith("~", StringComparison.Ordinal));
        }

        [Test]
        public void DocumentationAndSamplesArePresent()
        {
            // `~` folders are not imported by Unity (no .meta needed); the package still ships them.
            foreach (var file in new[] { "Documentation~/index.md", "Documentation~/quickstart.md", "Samples~/VirtualMarket/README.md",
                "CHANGELOG.md", "LICENSE.md", "Third Party Notices.md" })
                Assert.IsTrue(File.Exists(Path.Combine(Root, file)), file + " is missing");
            // Relative links between the documentation pages resolve.
            var broken = new List<string>();
            foreach (var page in Directory.GetFiles(Path.Combine(Root, "Documentation~"), "*.md"))
                foreach (Match m in Regex.Matches(File.ReadAllText(page), @"\]\(([^)#:]+)(#[^)]*)?\)"))
                    if (!File.Exists(Path.Combine(Path.GetDirectoryName(page), m.Groups[1].Value)))
                        broken.Add(Path.GetFileName(page) + " -> " + m.Groups[1].Value);
            Assert.IsEmpty(broken, "broken links: " + string.Join(", ", broken.ToArray()));
        }
    }
}
